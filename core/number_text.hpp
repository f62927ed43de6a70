#pragma once
// A number in a message of the core (a ParameterError's detail, a plausibility finding, a reason
// a statistic is withheld), as "%.6g" prints it: one spelling for every such message.

#include <cstdio>
#include <string>

namespace aeroresp {

inline std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace aeroresp
