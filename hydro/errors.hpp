// Error type for bad hydrodynamic input: files, options, physically impossible parameters.
#pragma once

#include <stdexcept>
#include <string>

namespace heavesim {

/// Carries where the bad input is: `source` (a file path, or a parameter set such as
/// "platform parameters"), a 1-based `line` (0 when the problem is not tied to one line) and
/// the `field`. what() reads "source:line: field: message" (":line" omitted when 0).
class HydroInputError : public std::runtime_error {
 public:
  HydroInputError(std::string source, int line, std::string field, const std::string& message)
      : std::runtime_error(format(source, line, field, message)),
        source(std::move(source)),
        line(line),
        field(std::move(field)) {}
  std::string source;
  int line;
  std::string field;

 private:
  static std::string format(const std::string& s, int line, const std::string& f, const std::string& m) {
    std::string r;
    r.reserve(s.size() + f.size() + m.size() + 16);
    r.append(s);
    if (line > 0) r.append(":").append(std::to_string(line));
    r.append(": ").append(f).append(": ").append(m);
    return r;
  }
};

}  // namespace heavesim
