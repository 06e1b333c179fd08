#pragma once
// A case-file section's keys, each declared once (in the manner of deal.II's
// ParameterHandler::declare_entry): name, type, range or choices, unit, documentation and whether
// it enters the restart hash; the default is the section struct's own initial value. From that
// one declaration come
//   - the reading of the section (KeyTable::read: SectionReader with the default and the range),
//   - the section's table in docs/configuration.md (KeyTable::docs; build/bin/config_doc writes
//     it, ctest ConfigurationDocIsGenerated fails when the file is stale),
//   - the restart hash (CaseConfig::restart_hash: every key enters it unless declared
//     Restart::may_change) and what a continuation may change (Restart::may_change_on_continuation),
//   - the fluid's steady-flow hash (config::steady_flow_hash: only the keys declared
//     SteadyFlow::defines enter it).
// Rules between keys (max >= min, ...) stay code after read(), and name the key they check.
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <string>
#include <vector>

#include "common/config/config_reader.hpp"

namespace aero::config {

/// Whether a key enters the restart hash: a restart from a checkpoint refuses a case file that
/// differs from the run's in a `fixed` key; a `may_change` key (the run's length, output and
/// transport settings, nothing the state at a checkpoint depends on) may differ.
/// `fixed_default_as_before` is `fixed` with a promise made by the key's declaration: its default
/// does what the code did before the key existed (e.g. a new scheme's switch whose default is the
/// scheme there was). A checkpoint written before the key was added (its run folder's record of
/// the restart keys lacks it: config/restart_record.hpp) then continues when this run leaves the
/// key at its default; any other value, or any other difference, is refused. Declare it only
/// where the promise holds: it is what makes that restart sound.
/// `may_change_on_continuation` is `fixed` on a restart, but may differ on a continuation: a new
/// run started from another run's checkpoint set of step K (scripts/run.sh --continue-from OLD_RUN
/// --from-step K; [coupler] continued_from, continued_from_step), which the run asks for
/// explicitly. Declare it only for a key that enters no state a checkpoint holds, so that the
/// old state is a valid initial condition under the new value (the dynamic pressure: the fluid's
/// state is non-dimensional, q enters only the dimensional pressures and the loads).
enum class Restart { fixed,
                     may_change,
                     fixed_default_as_before,
                     may_change_on_continuation };

/// Whether a key enters the steady-flow hash (config::steady_flow_hash), which a steady-start file
/// (the fluid's steady_flow.bin) carries: `defines` the keys the non-dimensional steady flow
/// depends on (geometry, grid, Mach, alpha, gamma, the spatial scheme, the steady iteration);
/// `independent` the others (the dimensional free stream, the unsteady scheme, outputs, the
/// structure, the coupler).
enum class SteadyFlow { independent,
                        defines };

/// The hash rules of a key: a Restart, a SteadyFlow, or both ({Restart::may_change, steady}).
struct Hashes {
  Restart restart = Restart::fixed;
  SteadyFlow steady_flow = SteadyFlow::independent;
  Hashes() = default;
  Hashes(Restart r) : restart(r) {}         // NOLINT: a rule converts implicitly
  Hashes(SteadyFlow s) : steady_flow(s) {}  // NOLINT: a rule converts implicitly
  Hashes(Restart r, SteadyFlow s) : restart(r), steady_flow(s) {}
};

/// One key as documented: what docs/configuration.md shows and the restart-hash rule reads.
struct KeyDoc {
  std::string name;
  std::string type;  ///< number | integer | boolean | string | number[2] | integer[3]
  std::string default_text;
  std::string range_text;  ///< "[0, 1e8]", "> 0", "`a`, `b`", "" (none)
  std::string unit;        ///< "s", "m", "-", "steps", "" (none: booleans, choices, paths)
  std::string doc;
  Restart restart = Restart::fixed;
  SteadyFlow steady_flow = SteadyFlow::independent;
};

/// A number as the docs write it: 6 significant digits, exponents without padding (1e-4, 1e8).
std::string doc_number(double v);
/// A range as the docs write it: "> 0", ">= 1", "[0, 1e8]", "(0, 2]".
std::string doc_range(const Range& r);

/// Each entry names its field by a member pointer (`&S::dt_s`) or, for a field of a member, by
/// a function returning a reference to it (`[](S& s) -> double& { return s.planform.root_chord_m; }`).
template <class S>
class KeyTable {
 public:
  explicit KeyTable(std::string section) : section_(std::move(section)) {}

  template <class F>
  KeyTable& real(const char* name, F field, Range range, const char* unit, const char* doc,
                 Hashes hashes = {}, const char* range_text = nullptr) {
    add(
        {name, "number", "", range_text ? range_text : doc_range(range), unit, doc, hashes.restart, hashes.steady_flow},
        [=](S& s) { return doc_number(std::invoke(field, s)); },
        [=](SectionReader& r, S& s) { std::invoke(field, s) = r.get_double(name, std::invoke(field, s), range); });
    return *this;
  }
  template <class F>
  KeyTable& integer(const char* name, F field, Range range, const char* unit, const char* doc,
                    Hashes hashes = {}, const char* range_text = nullptr) {
    add(
        {name, "integer", "", range_text ? range_text : doc_range(range), unit, doc, hashes.restart, hashes.steady_flow},
        [=](S& s) { return std::to_string(std::invoke(field, s)); },
        [=](SectionReader& r, S& s) {
          auto& v = std::invoke(field, s);
          v = static_cast<std::remove_reference_t<decltype(v)>>(r.get_int(name, v, range));
        });
    return *this;
  }
  /// A fixed-length array of integers (`std::array<int, N>`), each in `range`.
  template <class F>
  KeyTable& integers(const char* name, F field, Range range, const char* unit, const char* doc, Hashes hashes = {}) {
    S probe{};
    const std::size_t n = std::invoke(field, probe).size();
    add(
        {name, "integer[" + std::to_string(n) + "]", "", doc_range(range), unit, doc, hashes.restart, hashes.steady_flow},
        [=](S& s) {
          std::string t = "[";
          for (const int v : std::invoke(field, s)) t += (t.size() > 1 ? ", " : "") + std::to_string(v);
          return t + "]";
        },
        [=](SectionReader& r, S& s) {
          auto& a = std::invoke(field, s);
          const auto v = r.get_int_array(name, std::vector<std::int64_t>(a.begin(), a.end()), range, a.size());
          for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<int>(v[i]);
        });
    return *this;
  }
  template <class F>
  KeyTable& boolean(const char* name, F field, const char* doc, Hashes hashes = {}) {
    add(
        {name, "boolean", "", "", "", doc, hashes.restart, hashes.steady_flow},
        [=](S& s) { return std::string(std::invoke(field, s) ? "true" : "false"); },
        [=](SectionReader& r, S& s) { std::invoke(field, s) = r.get_bool(name, std::invoke(field, s)); });
    return *this;
  }
  template <class F>
  KeyTable& choice(const char* name, F field, std::vector<std::string> choices, const char* doc,
                   Hashes hashes = {}) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "`" : ", `") + c + "`";
    add(
        {name, "string", "", list, "", doc, hashes.restart, hashes.steady_flow}, [=](S& s) { return "`\"" + std::invoke(field, s) + "\"`"; },
        [=](SectionReader& r, S& s) { std::invoke(field, s) = r.get_choice(name, std::invoke(field, s), choices); });
    return *this;
  }
  template <class F>
  KeyTable& string(const char* name, F field, const char* doc, Hashes hashes = {}) {
    add(
        {name, "string", "", "", "", doc, hashes.restart, hashes.steady_flow}, [=](S& s) { return "`\"" + std::invoke(field, s) + "\"`"; },
        [=](SectionReader& r, S& s) { std::invoke(field, s) = r.get_string(name, std::invoke(field, s)); });
    return *this;
  }
  /// A key read by `read` (a rule of its own: a required key, one of two keys), documented by `doc`
  /// (its default_text as given).
  KeyTable& custom(KeyDoc doc, std::function<void(SectionReader&, S&)> read) {
    const std::string def = doc.default_text;
    add(
        std::move(doc), [=](S&) { return def; }, std::move(read));
    return *this;
  }

  /// Reads every key into `s`, in the order declared; a key absent from the file keeps the value
  /// `s` has (the struct's default).
  void read(SectionReader& r, S& s) const {
    for (const auto& e : entries_) e.read(r, s);
  }

  /// Every key as documented, defaults from a default-constructed S.
  [[nodiscard]] std::vector<KeyDoc> docs() const {
    S defaults{};
    std::vector<KeyDoc> out;
    for (const auto& e : entries_) {
      KeyDoc d = e.doc;
      d.default_text = e.default_text(defaults);
      out.push_back(std::move(d));
    }
    return out;
  }
  [[nodiscard]] const std::string& section() const { return section_; }

 private:
  struct Entry {
    KeyDoc doc;
    std::function<std::string(S&)> default_text;
    std::function<void(SectionReader&, S&)> read;
  };
  void add(KeyDoc d, std::function<std::string(S&)> def, std::function<void(SectionReader&, S&)> read) {
    entries_.push_back({std::move(d), std::move(def), std::move(read)});
  }

  std::string section_;
  std::vector<Entry> entries_;
};

}  // namespace aero::config
