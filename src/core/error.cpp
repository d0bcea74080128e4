#include "core/error.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace pathlab {

std::string SourceLoc::str() const {
  if (line <= 0) return file.empty() ? std::string("<input>") : file;
  return (file.empty() ? std::string("<input>") : file) + ":" + std::to_string(line) + ":" +
         std::to_string(column > 0 ? column : 1);
}

InputError::InputError(const SourceLoc& loc, const std::string& message)
    : std::runtime_error(loc.str() + ": " + message), loc_(loc) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

namespace {
std::atomic<int> gWarnings{0};
std::atomic<bool> gQuiet{false};
std::mutex gWarnMutex;
std::function<void(const std::string&)> gSink;  // guarded by gWarnMutex
}  // namespace

void warning(const SourceLoc& loc, const std::string& message) {
  warning(loc.str() + ": warning: " + message);
}

void warning(const std::string& message) {
  ++gWarnings;
  std::lock_guard<std::mutex> lock(gWarnMutex);
  if (gSink) {
    gSink(message);
    return;
  }
  if (gQuiet) return;
  std::fprintf(stderr, "%s\n", message.c_str());
}

void note(const std::string& message) {
  std::lock_guard<std::mutex> lock(gWarnMutex);
  if (gQuiet) return;
  std::fprintf(stderr, "note: %s\n", message.c_str());
}

int warningCount() { return gWarnings.load(); }
void setWarningsQuiet(bool quiet) { gQuiet = quiet; }
void setWarningSink(std::function<void(const std::string&)> sink) {
  std::lock_guard<std::mutex> lock(gWarnMutex);
  gSink = std::move(sink);
}

}  // namespace pathlab
