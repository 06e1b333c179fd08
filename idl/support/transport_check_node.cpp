#include "support/transport_check_node.hpp"

#include <stdexcept>

#include "log/log.hpp"
#include "support/transport_check.hpp"

namespace aero::bus::check {

int answer_commands(transport::NodeLink& link, double timeout_s, std::size_t n_points, const NodeLabels& labels,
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
        link.report(c, NodeState::stopped, "transport check: " + std::to_string(book.subiterations()) + " " +
                                               labels.received + " checked, " +
                                               std::to_string(book.committed_step()) + " steps committed");
        link.flush(timeout_s);
        log::info("transport check passed: ", book.subiterations(), " ", labels.received, " of ", n_points, " ",
                  labels.points, " checked over ", book.committed_step(), " steps; stopping (", c.reason, ")");
        return 0;
      default:
        throw std::runtime_error(std::string("the transport check mode does not implement ") +
                                 transport::to_string(c.kind));
    }
  }
}

}  // namespace aero::bus::check
