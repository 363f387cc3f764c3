// femservo spy: lcm-spy on the installed Java with femservo's types. Debian's
// lcm-spy script passes -Xincgc, which Java 17 refuses.
#include <cstdio>
#include <filesystem>

#include "procs/femservo_tool/child_process.h"
#include "procs/femservo_tool/commands.h"
#include "procs/runtime/data_files.h"

namespace femservo::tool {
namespace {

std::string FirstExisting(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

int Run(const std::string& url, bool list_types, const std::string& jar_opt) {
  const std::string lcm_jar = FirstExisting({"/usr/share/java/lcm.jar", "/usr/local/share/java/lcm.jar"});
  const std::string chart_jar = FirstExisting({"/usr/share/java/jchart2d.jar"});
  const std::string types_jar =
      FirstExisting({jar_opt, InstalledDataDir() + "/java/femservo_lcmtypes.jar", FEMSERVO_LCMTYPES_JAR});
  if (lcm_jar.empty() || chart_jar.empty()) {
    std::fprintf(stderr, "femservo spy: needs liblcm-java and libjchart2d-java (scripts/install-deps)\n");
    return 2;
  }
  if (types_jar.empty()) {
    std::fprintf(stderr, "femservo spy: femservo_lcmtypes.jar not built (needs a JDK; scripts/install-deps)\n");
    return 2;
  }
  const std::string cp = types_jar + ":" + lcm_jar + ":" + chart_jar;
  std::vector<std::string> argv = {"java", "-cp", cp};
  if (list_types) {
    argv.push_back("lcm.util.ClassDiscoverer");
  } else {
    argv.insert(argv.end(), {"lcm.spy.Spy", "--lcm-url=" + url});
  }
  // Spy finds the types it can decode on java.class.path.
  return WaitForChildren({Spawn(argv)});
}

}  // namespace

void AddSpyCommand(CLI::App& app, int* rc) {
  auto* cmd = app.add_subcommand("spy", "lcm-spy with femservo's message types");
  auto url = std::make_shared<std::string>();
  auto list = std::make_shared<bool>(false);
  auto jar = std::make_shared<std::string>();
  cmd->add_option("--lcm-url", *url, "LCM URL");
  cmd->add_flag("--list-types", *list, "print the LCM types on the class path and exit (no display needed)");
  cmd->add_option("--types-jar", *jar, "jar of message types (default: the one built with femservo)");
  cmd->callback([=] { *rc = Run(Url(*url), *list, *jar); });
}

}  // namespace femservo::tool
