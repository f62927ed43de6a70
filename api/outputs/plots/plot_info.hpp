#pragma once
// What the plot catalog lists for a result: a name for the URL, a title for people and the kind
// of chart (so a client can group them).

#include <string>

namespace aeroresp::api::plots {

struct PlotInfo {
  std::string name;   // unique within a result; the URL's {name} (percent-encoded in hrefs); may hold a
                      // coordinate's '@' and '+' (bending_moment@S, lateral_acceleration@1e+1)
  std::string title;  // as printed on the figure
  std::string kind;   // "time_history", "wind_response", "probability", ...
};

}  // namespace aeroresp::api::plots
