#pragma once
// A parameter outside the range the physics or the numerics admits. The core's validate()
// functions throw it naming the parameter by its path in the core's parameter set, written as a
// relative JSON pointer ("/mu", "/separated_flow/1/load_station_m", "/grid/step_m"): the job
// documents use the same names, so the api turns it into the request's pointer by prefixing the
// object it read the parameters from. The api never has to read the message to know the field.
//
// It derives from std::invalid_argument, so callers that only care that the input was bad catch
// it as before. A plain std::invalid_argument thrown by the core is a precondition the caller
// guarantees (sizes that agree, ascending grids, values a validate() already passed): reaching
// one from a job is a programming error (docs/design.md §4, "Bad input").

#include <stdexcept>
#include <string>
#include <utility>

namespace aeroresp {

class ParameterError : public std::invalid_argument {
 public:
  // `path`: "/name" or "/group/index/name" (RFC 6901 form, tokens unescaped-safe: names of
  // parameters never contain '/' or '~'). "" when the error concerns the parameter set as a whole.
  ParameterError(std::string path, const std::string& message)
      : std::invalid_argument(message), path_(std::move(path)) {}

  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

// Throws ParameterError(path, message) unless `condition` holds.
inline void require_parameter(bool condition, const char* path, const char* message) {
  if (!condition) throw ParameterError(path, message);
}

}  // namespace aeroresp
