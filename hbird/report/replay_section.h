// The report's interactive 3D replay: the stand drawn by three.js (inlined,
// with its licence) from the run's model_geometry.json and posed by the
// recorded qpos, with play, pause, scrub, speed, orbit and zoom, a trial
// chooser, a second trial and the reference attitude as translucent
// ghosts, the disturbance force as an arrow, and a time cursor it shares
// with the page's time plots (img[data-time-axis]). The page makes no
// network request: everything is in it.
//
// For tests, the player writes its state as JSON into <pre
// id="replay-state"> after every frame it draws and offers
// window.hbirdReplay (seek, selectTrial, setGhost, play, pause).
#ifndef HBIRD_REPORT_REPLAY_SECTION_H_
#define HBIRD_REPORT_REPLAY_SECTION_H_

#include <string>

#include "hbird/report/replay_data.h"

namespace hbird {

// Whether this build carries three.js (scripts/setup.sh installs it).
bool ReplayAvailable();

// three.js's ES module rewritten as a classic script body that defines
// `const THREE = {...}` (its exports), so it can share one inline module
// with the player. Exposed for tests.
std::string ThreeJsAsConstant();

// The <h2> and the replay of `data` (replay_data.h), or a paragraph saying
// why there is none.
std::string ReplaySection(const ReplayData& data);

}  // namespace hbird

#endif  // HBIRD_REPORT_REPLAY_SECTION_H_
