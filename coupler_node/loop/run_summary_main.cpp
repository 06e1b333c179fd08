// run_summary RUN_DIR [options] NODE=CODE...: the launcher's (scripts/launch_lib.sh) last word on
// a run, so that the shell only starts processes and forwards signals. Given the exit code of each
// node, it reads RUN_DIR/summary.json (written by the coupler on every exit path it lives through)
// and
//  - when the coupler could not write the final state (killed, failed before it wrote summary.json,
//    or stopped by the launcher after a node died before the coupler noticed), writes it: status
//    "failed" with failed_node and a message (with the failed node's last log line when it ended
//    by itself), or "stopped" after --interrupted; so summary.json never stays "running";
//  - prints the run's one outcome line on stderr ("run.sh: fluid_node failed (exit 4): ...") and
//    its final status on stdout: completed, failed, stopped, transport-check (a completed
//    transport check: summary.json's mode; no physics computed, nothing to post-process), or none
//    (a coupler that ended with exit 0 without writing summary.json);
//  - exits with the run's exit code: that of the node that failed (docs/exit_codes.md), 128 +
//    signal when stopped, 0 when completed;
//  - a completed run after which a physics node failed by itself (e.g. its own last outputs, or
//    mpirun's "a process returned a non-zero exit code" at the end) is not a clean finish: the
//    coupled results stand (status "completed": every step was committed by all three nodes), the
//    node's failure is recorded in summary.json "failed_after_completion" {node, exit, message},
//    the outcome line names it and the exit code is the node's. A node that the launcher had to
//    stop after the run ended (--late: it did not exit within the launcher's wait) is not counted.
// Options:
//   --script NAME      prefix of the outcome line (run.sh)
//   --first NODE       the first node that exited non-zero by itself (before the launcher sent
//                      any signal)
//   --interrupted SIG  the launcher received signal SIG (2 INT, 15 TERM) and forwarded it
//   --log-suffix S     the nodes' logs are RUN_DIR/<node>S.log (their last line is their final line)
//   --run-id ID        this launch's run id: a summary.json of another run id (an earlier launch in
//                      the same folder, e.g. before a restart) is not this launch's final state
//   --late NODE        NODE had not exited when the launcher stopped it after the coupler ended
//                      (repeatable): its exit code is the launcher's signal, not its own
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/cli/command_line.hpp"
#include "common/error/failure.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/json_file.hpp"

namespace {

using aero::io::Json;
using aero::io::json_string;

std::string last_line(const std::string& path) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  return last;
}

std::string meaning(int code) {
  if (code > 128) {
    const int sig = code - 128;
    return "killed by signal " + std::to_string(sig) +
           (sig == SIGKILL ? " (SIGKILL)" : sig == SIGTERM ? " (SIGTERM)"
                                        : sig == SIGINT    ? " (SIGINT)"
                                                           : "");
  }
  switch (code) {
    case 1: return "an unexpected error";
    case 2: return "a bad command line or case file";
    case 3: return "a bad input file";
    case 4: return "the solution failed";
    case 5: return "another node failed";
    case 6: return "an output could not be written";
    case 7: return "the nodes disagree or one stopped answering";
    default: return "exit code " + std::to_string(code);
  }
}

/// A completed run: 0, or the code of a physics node that failed by itself after the coupler
/// completed (recorded in summary.json "failed_after_completion", named on stderr).
int completed_outcome(Json& j, const std::string& path, const std::string& script, const std::string& suffix,
                      const std::string& dir, const std::map<std::string, int>& codes,
                      const std::vector<std::string>& late) {
  for (const char* node : {"fluid_node", "structure_node"}) {
    const auto it = codes.find(node);
    if (it == codes.end() || it->second == 0) continue;
    if (std::find(late.begin(), late.end(), node) != late.end()) continue;  // the launcher's signal
    const std::string log = dir + "/" + node + suffix + ".log";
    const std::string line = last_line(log);
    const std::string message = std::string(node) + " exited with code " + std::to_string(it->second) + " (" +
                                meaning(it->second) + ") after the coupler had completed the run" +
                                (line.empty() ? "" : ": " + line);
    Json failure = Json::object();
    failure["node"] = node;
    failure["exit"] = it->second;
    failure["message"] = message;
    j["failed_after_completion"] = failure;
    try {
      aero::io::write_json_atomic(path, j);
    } catch (const aero::io::FileError&) {
      aero::io::overwrite_in_place(path, aero::io::json_text(j));
    }
    std::fprintf(stderr,
                 "%s: %s failed (exit %d) after the coupler completed the run: %s. The coupled results "
                 "(history.csv, summary.json) are complete; %s's own outputs may not be (see %s)\n",
                 script.c_str(), node, it->second, message.c_str(), node, log.c_str());
    return it->second;
  }
  return 0;
}

/// The command line as CLI11 collects it (text, converted strictly by cli/command_line.hpp).
struct Arguments {
  CLI::App app{"", "run_summary"};
  bool help = false;
  std::string dir, script = "run", first, interrupted, suffix, run_id;
  std::vector<std::string> node_codes, late;

  Arguments() {
    app.set_help_flag();
    app.allow_extras();  // unknown flags get cli::parse_command_line's hints
    app.get_formatter()->column_width(24);
    app.add_option("RUN_DIR", dir, "the run folder (its summary.json)")->type_name("");
    app.add_option("NODE=CODE", node_codes, "each node's exit code, e.g. fluid_node=0")->type_name("");
    app.add_option("--script", script, "prefix of the outcome line (run.sh)")->type_name("NAME");
    app.add_option("--first", first, "the first node that exited non-zero by itself")->type_name("NODE");
    app.add_option("--interrupted", interrupted, "the launcher received signal SIG (2 INT, 15 TERM) and forwarded it")
        ->type_name("SIG");
    app.add_option("--log-suffix", suffix, "the nodes' logs are RUN_DIR/<node>S.log")->type_name("S");
    app.add_option("--run-id", run_id, "this launch's run id")->type_name("ID");
    app.add_option("--late", late, "NODE had not exited when the launcher stopped it (repeatable)")->type_name("NODE");
    app.add_flag("--help,-h", help, "print this help");
  }

  [[nodiscard]] std::string usage() const {
    return aero::cli::help_text(app, "run_summary RUN_DIR [--script NAME] [--first NODE] [--interrupted SIG] "
                                     "[--log-suffix S] [--run-id ID] [--late NODE]... NODE=CODE...");
  }

  /// --interrupted as a signal number (0: not given).
  [[nodiscard]] int signal() const {
    if (interrupted.empty()) return 0;
    const int sig = aero::cli::integer_value("--interrupted", interrupted);
    if (sig < 1 || sig > 64)
      throw aero::cli::UsageError("--interrupted " + interrupted + ": give a signal number 1..64 (2 INT, 15 TERM)");
    return sig;
  }

  /// The NODE=CODE words as a map; UsageError for a word without '=' or a code that is not 0..255.
  [[nodiscard]] std::map<std::string, int> codes() const {
    std::map<std::string, int> out;
    for (const std::string& w : node_codes) {
      const auto eq = w.find('=');
      if (eq == std::string::npos || eq == 0)
        throw aero::cli::UsageError("unexpected argument '" + w + "' (give each node's exit code as NODE=CODE, e.g. "
                                                                  "fluid_node=4)");
      const std::string node = w.substr(0, eq);
      int code = -1;
      try {
        code = aero::cli::integer_value(node, w.substr(eq + 1));
      } catch (const aero::cli::UsageError&) {
      }
      if (code < 0 || code > 255)
        throw aero::cli::UsageError(w + ": the exit code must be an integer in 0..255 (give NODE=CODE, e.g. "
                                        "fluid_node=4)");
      out[node] = code;
    }
    return out;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  try {
    aero::cli::parse_command_line(args.app, argc, argv, {"--log-suffix"});  // "": the first launch's logs
    if (args.help) {
      std::fputs(args.usage().c_str(), stdout);
      return 0;
    }
    if (args.dir.empty()) throw aero::cli::UsageError("give the run folder: run_summary RUN_DIR NODE=CODE...");
    const std::string& dir = args.dir;
    const std::string& script = args.script;
    const std::string& first = args.first;
    const std::string& suffix = args.suffix;
    const std::string& run_id = args.run_id;
    const int interrupted = args.signal();
    std::map<std::string, int> codes = args.codes();
    const std::string path = dir + "/summary.json";
    Json j = Json::object();
    if (std::filesystem::exists(path)) {
      try {
        j = aero::io::read_json_object(path);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: warning: %s (rewritten)\n", script.c_str(), e.what());
      }
    }
    std::string status = json_string(j, "status");
    const auto code_of = [&](const std::string& n) { return codes.count(n) ? codes[n] : 0; };
    const int coupler_code = code_of("coupler_node");
    if (!run_id.empty() && json_string(j, "run_id") != run_id) {
      // An earlier launch's file (this coupler wrote none): keep what it says of the case, not its outcome.
      for (const char* key : {"status", "message", "failed_node"}) j.erase(key);
      j["run_id"] = run_id;
      status = "";
    }
    const bool coupler_final = (status == "completed" || status == "failed" || status == "stopped") &&
                               !(coupler_code > 128 && status != "stopped") &&
                               !(status == "completed" && coupler_code != 0);
    // A coupler that ended with exit 0 without a summary.json: its exit code is the outcome.
    if (status.empty() && coupler_code == 0 && first.empty() && !interrupted) {
      std::puts("none");
      return 0;
    }
    // A node that failed after the coupler completed the run (after its STOPPED) may exit before
    // the coupler does: that is a failure after completion (below), not a run the coupler missed.
    const bool completed = coupler_final && status == "completed";
    if (!first.empty() && first != "coupler_node" && status != "failed" && !completed) {
      // A node died by itself and the coupler did not record it (it had not noticed yet).
      const std::string line = last_line(dir + "/" + first + suffix + ".log");
      j["status"] = "failed";
      j["failed_node"] = first;
      j["message"] = first + " exited with code " + std::to_string(code_of(first)) + " (" + meaning(code_of(first)) +
                     ") before the coupler recorded it" + (line.empty() ? "" : ": " + line);
    } else if (!coupler_final) {
      if (interrupted) {
        j["status"] = "stopped";
        j["message"] = std::string("stopped by signal ") + std::to_string(interrupted) +
                       "; the coupler did not write its final state in time (the files hold the steps it completed)";
      } else if (coupler_code > 128) {  // killed
        j["status"] = "failed";
        j["failed_node"] = "coupler_node";
        j["message"] = "coupler_node " + meaning(coupler_code) +
                       " before it wrote the run's final state; history.csv holds the steps it completed (restart "
                       "from the last checkpoint: scripts/run.sh --restart " +
                       dir + " --from-step K)";
      } else {  // it ended by itself before its summary (e.g. a bad case file): its final line says why
        const std::string line = last_line(dir + "/coupler_node" + suffix + ".log");
        j["status"] = "failed";
        j["failed_node"] = "coupler_node";
        j["message"] = "coupler_node exited with code " + std::to_string(coupler_code) + " (" + meaning(coupler_code) +
                       ") before it wrote the run's final state" + (line.empty() ? "" : ": " + line);
      }
    }
    if (json_string(j, "status") != status || !coupler_final) {
      try {
        aero::io::write_json_atomic(path, j);
      } catch (const aero::io::FileError&) {
        aero::io::overwrite_in_place(path, aero::io::json_text(j));
      }
    }
    status = json_string(j, "status");
    const std::string message = json_string(j, "message");
    if (status == "completed" && json_string(j, "mode") == "transport-check") {
      std::puts("transport-check");
      return completed_outcome(j, path, script, suffix, dir, codes, args.late);
    }
    std::puts(status.c_str());
    if (status == "completed") return completed_outcome(j, path, script, suffix, dir, codes, args.late);
    if (status == "stopped") {
      std::fprintf(stderr, "%s: the run was stopped: %s\n", script.c_str(), message.c_str());
      return interrupted ? 128 + interrupted : coupler_code > 0 ? coupler_code
                                                                : 128 + SIGTERM;
    }
    std::string node = json_string(j, "failed_node");
    if (node.empty()) node = "coupler_node";
    const int rc = code_of(node) != 0 ? code_of(node) : coupler_code != 0 ? coupler_code
                                                                          : 1;
    std::fprintf(stderr, "%s: %s failed (exit %d): %s\n", script.c_str(), node.c_str(), rc, message.c_str());
    return rc;
  } catch (const aero::cli::UsageError& e) {
    std::fprintf(stderr, "%srun_summary: error: %s\n", args.usage().c_str(), e.what());
    return aero::code(aero::ExitCode::usage);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "run_summary: error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "run_summary: error: an exception of unknown type\n");
    return 1;
  }
}
