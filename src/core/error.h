// Errors and warnings that point at a place in an input file. Every user-facing problem with a
// scene is reported as "file:line:col: message"; errors are exceptions caught by the CLI (exit 1),
// warnings are printed once and rendering goes on with a documented fallback.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace pathlab {

struct SourceLoc {
  std::string file;  // as given (relative paths stay relative, as a compiler prints them)
  int line = 0;      // 1-based; 0 means "no position known"
  int column = 0;    // 1-based
  std::string str() const;  // "file:line:col" (or just "file" when no position is known)
};

// Thrown for malformed input (scene files, PLY files, images, command-line values).
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& message);
  explicit InputError(const std::string& message);  // message already complete
  const SourceLoc& loc() const { return loc_; }

 private:
  SourceLoc loc_;
};

// Prints "file:line:col: warning: message" to stderr (thread-safe). Silenced by setQuiet(true),
// except that the count of warnings is always kept.
void warning(const SourceLoc& loc, const std::string& message);
void warning(const std::string& message);
int warningCount();
void setWarningsQuiet(bool quiet);
// Prints "note: message" to stderr: information about what the program did on the user's behalf
// (e.g. integrator parameters dropped by --integrator), not a problem with the input, so it is
// not counted as a warning. Silenced like warnings.
void note(const std::string& message);

// While set, every warning's full text ("file:line:col: warning: message") goes to `sink` instead
// of stderr (still counted); an empty function restores printing. Calls are serialized. For tests
// that check which warnings a scene produces.
void setWarningSink(std::function<void(const std::string&)> sink);

}  // namespace pathlab
