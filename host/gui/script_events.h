// The script's `events` actions: what the Seismic window does, a line at a
// time. DATASET may be left out when the document has one catalogue.
//
//   events [DATASET] time FROM TO | time off      the time window (ISO 8601 UTC or seconds)
//   events [DATASET] magnitude MIN MAX | magnitude off
//   events [DATASET] colour ATTR                   magnitude, energy, time or any column
//   events [DATASET] size magnitude|energy|none
//   events [DATASET] density count|distribute [energy] [grid NAME | cells N] | density off
//   events [DATASET] play [DAYS_PER_SECOND] [once] | pause | advance SECONDS
//   events [DATASET] pick X Y Z                    the event a ray straight down through X Y Z hits
//
// Each line logs "DATASET: N of M events shown"; a density line waits for
// its grid, so the next line (a layer, a picture) sees it.
#pragma once

#include <string>
#include <vector>

namespace adit::gui {

class App;

// t: the line's tokens, t[0] == "events". Throws adit::Error with the usage.
void run_events_line(App& app, const std::vector<std::string>& t);

}  // namespace adit::gui
