// A scenario's `events:` (Scenario::events) as a campaign applies them: which
// events cover a trial, and the scenario that trial flies - the resolved
// scenario with the events' `set` applied (in list order, so a later event
// wins for the same key) and read again through the same checks as a file,
// so an event can set any key a file can.
#ifndef HBIRD_SCENARIO_SCENARIO_EVENTS_H_
#define HBIRD_SCENARIO_SCENARIO_EVENTS_H_

#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// Indices into scenario.events of the events covering `trial`, in order.
std::vector<int> ActiveEvents(const Scenario& scenario, int trial);

// Only those of `active` whose model follows the plant (EventModel::kFollows):
// what the controller is told about.
std::vector<int> FollowedEvents(const Scenario& scenario,
                                const std::vector<int>& active);

// The events that start at `trial` and reset the law.
bool ResetsLawAt(const Scenario& scenario, int trial);

// `base` with the `set` of `events` applied, checked as a scenario file is;
// its own events list is empty. The plugins `base` names must be in
// `registry`. Throws ScenarioError naming the event, where it is written and
// the key ("FILE:LINE:COL: events[0] 'payload': set KEY: ...").
Scenario ApplyEvents(const Scenario& base, const std::vector<int>& events,
                     const LawRegistry& registry);

// Reads every scenario the campaign will fly and believe (one per trial at
// which the active events change), so that a bad event fails when the file
// is read, not at trial 9. Throws ScenarioError as ApplyEvents does.
void CheckEvents(const Scenario& scenario, const LawRegistry& registry);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_EVENTS_H_
