// augtask-logger: records a run's LCM channels into an LCM log (lcm-logger's format) with
// memory that stays the same whatever a stranger sends (tools/logger.h).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "config/process_flags.h"
#include "tools/logger.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-logger: records LCM messages into an LCM log in lcm-logger's format "
      "(lcm-logplayer, LCM's EventLog and augtask-log2csv read it) until SIGINT or SIGTERM. "
      "It records the run's channels (PREFIX state, command, controller_status, plant_status, "
      "reference) and any --channel given, exact names only (at most 8), through the "
      "project's own receive path: fragmented messages and other channels are refused unread "
      "and not remembered, so its memory stays the same under attack. The log is written in "
      "place (events at most 0.1 s behind; on a write error it ends at its last whole event). "
      "Exit 0 when stopped, 1 on a bad flag, set-up or write error."};
  augtask::LoggerOptions o;
  o.lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix;
  std::vector<std::string> channels;
  app.add_option("log", o.path, "the LCM log to write (created or overwritten)")->required();
  app.add_option("--lcm-url", o.lcm_url, "LCM udpm URL (default " + o.lcm_url + ")");
  app.add_option("--channel-prefix", prefix,
                 "record the run channels with this prefix (default augtask/ when no --channel)");
  app.add_option("--channel", channels, "also record this exact channel (repeatable)")
      ->allow_extra_args(false);  // one name per --channel: a log path after it is the log
  app.add_flag("--quiet", o.quiet, "no start line (the summary and errors still print)");
  augtask::IgnoreSigpipe();
  if (const int code = augtask::ParseFlags(app, argc, argv); code >= 0) return code;
  if (!prefix.empty() || channels.empty()) {
    o.channels = augtask::RunChannelNames(prefix.empty() ? "augtask/" : prefix);
  }
  o.channels.insert(o.channels.end(), channels.begin(), channels.end());
  return augtask::RunLogger(o);
}
