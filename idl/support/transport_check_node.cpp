#include "idl/support/transport_check_node.hpp"

#include <stdexcept>

#include "common/log/log.hpp"
#include "idl/support/transport_check.hpp"

namespace aero::bus::check {

int answer_commands(transport::NodeLink& link, double timeout_s, std::size_t n_points, const NodeLabels& labels,
                    const transport::EndpointBase& data_in,
                    const std::function<void(const transport::Command&)>& subiterate) {
  using transport::CommandKind;
  using transport::NodeState;
  Bookkeeping book;
  for (;;) {
    const transport::Command c = link.next_command();
    book.on_command(c);
    switch (c.kind) {
      case CommandKind::init:
        link.report(c, NodeState::ready);
        break;
      case CommandKind::subiterate:
        subiterate(c);
        link.report(c, NodeState::subiterated);
        break;
      case CommandKind::commit:
        link.report(c, NodeState::committed);
        break;
      case CommandKind::stop:
        if (data_in.dropped() != 0 || data_in.repeated() != 0)
          throw std::runtime_error("transport check: topic '" + data_in.topic_name() + "': " +
                                   std::to_string(data_in.dropped()) + " sample(s) dropped (foreign or stale), " +
                                   std::to_string(data_in.repeated()) + " repeated or out of order");
        link.report(c, NodeState::stopped, "transport check: " + std::to_string(book.subiterations()) + " " + labels.received + " checked, " + std::to_string(book.committed_step()) + " steps committed");
        link.flush(timeout_s);
        log::info("transport check passed: ", book.subiterations(), " ", labels.received, " of ", n_points, " ",
                  labels.points, " checked over ", book.committed_step(), " steps, none dropped, repeated or out of ",
                  "order; stopping (", c.reason, ")");
        return 0;
      default:
        throw std::runtime_error(std::string("the transport check mode does not implement ") +
                                 transport::to_string(c.kind));
    }
  }
}

}  // namespace aero::bus::check
