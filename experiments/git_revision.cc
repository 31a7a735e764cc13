#include "experiments/git_revision.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace aio {

namespace {

#include "experiments/build_revision.inc"

// The checkout's revision, as GitRevision() writes it, or "unknown".
std::string CheckoutRevision() {
  const char* ws = std::getenv("BUILD_WORKSPACE_DIRECTORY");
  const std::string dir = ws ? ws : ".";
  const std::string cmd = "git -C '" + dir + "' rev-parse HEAD 2>/dev/null; git -C '" +
                          dir + "' status --porcelain 2>/dev/null | head -1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return "unknown";
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof(buf), pipe.get())) out += buf;
  const size_t nl = out.find('\n');
  if (nl == std::string::npos) return "unknown";
  std::string rev = out.substr(0, nl);
  if (out.size() > nl + 1) rev += " (with uncommitted changes)";
  return rev;
}

}  // namespace

std::string GitRevision() {
  std::string built = kBuildCommit;
  if (kBuildDirty) built += " (with uncommitted changes)";
  const std::string checkout = CheckoutRevision();
  if (built == "unknown") return checkout;
  if (checkout == built || checkout == "unknown") return built;
  return built + " (run from a checkout at " + checkout + ")";
}

}  // namespace aio
