// augtask-scenario: the one scenario loader, for scripts. Loads and validates a scenario file
// (exactly as the plant and the controller do) and prints it as JSON, or one value of it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "config/scenario.h"
#include "config/scenario_json.h"

int main(int argc, char** argv) {
  CLI::App app{
      "augtask-scenario: load and validate a scenario file as the plant and the controller do, "
      "and print it as JSON (every key, defaults filled in, paths resolved) or one value of it. "
      "Exit 1 with the loader's message if the file is not a valid scenario."};
  std::string file, key;
  bool json = false;
  app.add_option("file", file, "scenario YAML file")->required();
  app.add_flag("--json", json, "print the whole scenario as JSON (the default)");
  app.add_option("--get", key,
                 "print one value, by its dotted path (e.g. name, lcm.url, solver.epsilon, "
                 "tasks.6.component); strings without quotes");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string text = augtask::ScenarioToJson(augtask::LoadScenario(file));
    if (key.empty()) {
      std::printf("%s\n", text.c_str());
      return 0;
    }
    nlohmann::json value = nlohmann::json::parse(text);
    std::string path = key;
    for (std::size_t dot; !path.empty();
         path = dot == std::string::npos ? "" : path.substr(dot + 1)) {
      dot = path.find('.');
      const std::string part = path.substr(0, dot);
      if (value.is_array() && !part.empty() &&
          part.find_first_not_of("0123456789") == std::string::npos &&
          std::stoul(part) < value.size()) {
        value = value[std::stoul(part)];
      } else if (value.is_object() && value.contains(part)) {
        value = value[part];
      } else {
        std::fprintf(stderr, "augtask-scenario: %s: no key '%s' in the scenario\n", file.c_str(),
                     key.c_str());
        return 1;
      }
    }
    std::printf("%s\n",
                value.is_string() ? value.get<std::string>().c_str() : value.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "augtask-scenario: error: %s\n", e.what());
    return 1;
  }
}
