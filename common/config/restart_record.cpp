#include "common/config/restart_record.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "common/io/atomic_file.hpp"

namespace aero::config {

namespace {

namespace fs = std::filesystem;

/// ("section.key", value) in the order of the lines.
using Lines = std::vector<std::pair<std::string, std::string>>;

Lines parse_record(const std::string& text) {
  Lines out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    out.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  return o.str();
}

/// A resolved configuration (<node>.resolved.toml) as "section.key = value" lines, in the file's order.
Lines lines_of_resolved(const std::string& text) {
  Lines out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line.front() == '[' && line.back() == ']') {
      section = line.substr(1, line.size() - 2);
      continue;
    }
    const auto eq = line.find(" = ");
    if (section.empty() || line.empty() || line[0] == '#' || eq == std::string::npos) continue;
    out.emplace_back(section + "." + line.substr(0, eq), line.substr(eq + 3));
  }
  return out;
}

/// The record of those lines: the keys that enter the restart hash now, and `also` (a key that
/// may change on a restart now but may have entered the hash of the version that wrote them).
std::string record_of(const Lines& lines, const std::string& also = "") {
  std::string out;
  for (const auto& [k, v] : lines) {
    const auto dot = k.find('.');
    if (k == also || !may_change_on_restart(k.substr(0, dot), k.substr(dot + 1))) out += k + " = " + v + "\n";
  }
  return out;
}

/// The record of restart hash `written` in run_dir and the file it came from, or {"", ""}.
std::pair<std::string, std::string> find_record(const std::string& run_dir, const std::string& written) {
  std::error_code ec;
  const fs::path own = restart_record_path(run_dir, written);
  if (fs::is_regular_file(own, ec)) {
    std::string text = slurp(own);
    if (hex16(fnv1a64(text)) == written) return {text, own.string()};
  }
  std::vector<fs::path> candidates;
  for (const auto& e : fs::directory_iterator(run_dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool resolved = name.size() > 14 && name.compare(name.size() - 14, 14, ".resolved.toml") == 0;
    const bool restart_case = name.rfind("restart-", 0) == 0 && name.size() > 10 &&
                              name.compare(name.size() - 10, 10, ".case.toml") == 0;
    if ((resolved || restart_case) && e.is_regular_file(ec)) candidates.push_back(e.path());
  }
  std::sort(candidates.begin(), candidates.end());
  for (const fs::path& c : candidates) {
    const Lines lines = lines_of_resolved(slurp(c));
    // This version's rule first; then with one key that may change now taken as fixed, as it was
    // before it was declared so (e.g. [fluid] forced_periods): the hash decides which is right.
    std::vector<std::string> also = {""};
    for (const auto& [k, v] : lines) {
      const auto dot = k.find('.');
      if (may_change_on_restart(k.substr(0, dot), k.substr(dot + 1))) also.push_back(k);
    }
    for (const std::string& a : also) {
      std::string text = record_of(lines, a);
      if (!text.empty() && hex16(fnv1a64(text)) == written) return {text, c.string()};
    }
  }
  return {"", ""};
}

std::string joined(const std::vector<std::string>& items, std::size_t at_most = 12) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < at_most; ++i) out += (i ? "; " : "") + items[i];
  if (items.size() > at_most) out += "; and " + std::to_string(items.size() - at_most) + " more";
  return out;
}

}  // namespace

std::string restart_record_path(const std::string& run_dir, const std::string& restart_hash_hex) {
  return (fs::path(run_dir) / "checkpoints" / ("restart_config_" + restart_hash_hex + ".txt")).string();
}

void write_restart_record(const CaseConfig& cfg, const std::string& run_dir) {
  const std::string path = restart_record_path(run_dir, cfg.restart_hash_hex());
  std::error_code ec;
  if (fs::exists(path, ec)) return;
  fs::create_directories(fs::path(path).parent_path(), ec);
  io::write_file_atomic(path, cfg.restart_record);
}

OtherRestartHash judge_restart_hash(const CaseConfig& cfg, const std::string& run_dir, const std::string& written) {
  OtherRestartHash out;
  if (written == cfg.restart_hash_hex()) {
    out.accepted = true;
    return out;
  }
  const auto [record, source] = find_record(run_dir, written);
  if (source.empty()) {
    out.why = "no record of the keys of restart hash " + written + " in " + run_dir + " (" +
              restart_record_path(run_dir, written) +
              ", or a <node>.resolved.toml of the launch that wrote it): the keys that differ cannot be named; compare "
              "the case with the run folder's resolved configuration of that launch";
    return out;
  }
  const Lines then = parse_record(record), now = parse_record(cfg.restart_record);
  const auto find = [](const Lines& l, const std::string& k) {
    return std::find_if(l.begin(), l.end(), [&](const auto& e) { return e.first == k; });
  };
  const auto split = [](const std::string& k) {
    const auto dot = k.find('.');
    return std::make_pair(k.substr(0, dot), dot == std::string::npos ? std::string() : k.substr(dot + 1));
  };
  // At the start of a continuation, the keys declared may_change_on_continuation may differ
  // (present in one record only: the dynamic pressure given in the other unit).
  const bool continuation = is_continuation_start(cfg);
  const auto continues = [&](const std::string& k) {
    const auto [section, key] = split(k);
    return may_change_on_continuation(section, key);
  };
  // A plain restart refused for such a key is told what would allow it.
  std::vector<std::string> only_on_continuation;
  const auto hint = [&](const std::string& k) {
    if (continues(k)) only_on_continuation.push_back(k);
    return "";
  };
  std::vector<std::string> refused, added_as_before;
  for (const auto& [k, v] : now) {
    const auto it = find(then, k);
    if (it == then.end()) {
      const auto [section, key] = split(k);
      const bool defaulted = std::find(cfg.defaulted.begin(), cfg.defaulted.end(), k) != cfg.defaulted.end();
      if (continuation && continues(k)) {
        out.continued.push_back({k, "", v});
      } else if (restart_default_as_before(section, key) && defaulted) {
        added_as_before.push_back(k);
      } else {
        refused.push_back(k + " (not a key when the checkpoint was written: added since; " + v + " now" +
                          (restart_default_as_before(section, key) ? ", not left at its default" : "") + hint(k) + ")");
      }
    } else if (it->second != v) {
      if (continuation && continues(k))
        out.continued.push_back({k, it->second, v});
      else
        refused.push_back(k + " (" + it->second + " then, " + v + " now" + hint(k) + ")");
    }
  }
  for (const auto& [k, v] : then) {
    if (find(now, k) != now.end()) continue;
    const auto [section, key] = split(k);
    if (continuation && continues(k)) {
      out.continued.push_back({k, v, ""});
      continue;
    }
    if (is_declared_key(section, key)) continue;  // it may change on a restart now
    refused.push_back(k + " (" + v + " then; not a key of this version: removed or renamed since)");
  }
  std::string continued;
  if (!out.continued.empty()) {
    std::vector<std::string> items;
    for (const KeyChange& c : out.continued)
      items.push_back(c.key + " (" + (c.then.empty() ? "not given" : c.then) + " then, " +
                      (c.now.empty() ? "not given" : c.now) + " now)");
    continued = "a continuation ([coupler] continued_from_step = " + std::to_string(cfg.coupler.continued_from_step) +
                "), where " + joined(items) + " may differ (Restart::may_change_on_continuation)";
  }
  std::string added;
  if (!added_as_before.empty()) {
    std::vector<std::string> names = added_as_before;
    added = "written before " + joined(names) + (names.size() > 1 ? " were" : " was") +
            " added; this run leaves " + (names.size() > 1 ? "them at their defaults" : "it at its default") +
            ", which do what the code did before (the keys' declarations promise it: Restart::fixed_default_as_before)";
  }
  if (refused.empty()) {
    out.accepted = true;
    std::string accepted = continued;
    if (!added.empty()) accepted += (accepted.empty() ? "" : "; ") + added;
    out.why = accepted.empty() ? "the same keys as " + source : accepted + "; the other keys as " + source;
    return out;
  }
  out.why = "the keys that differ from the configuration that wrote it (" + source + "): " + joined(refused) +
            (added.empty() ? "" : "; also " + added) + (continued.empty() ? "" : "; also " + continued);
  if (!only_on_continuation.empty())
    out.why += "; " + joined(only_on_continuation) + " may change only on a continuation into a new run folder (scripts/run.sh --continue-from RUN_DIR "
                                                     "--from-step K --out NEW)";
  return out;
}

}  // namespace aero::config
