// The names hbird looks up in the stand's MJCF model
// (models/hummingbird_stand.xml): one place, shared by the plant and the
// renderer, so a renamed element is changed once. A user's own model must
// use these names too.
#ifndef HBIRD_PLANT_MODEL_NAMES_H_
#define HBIRD_PLANT_MODEL_NAMES_H_

#include <array>

namespace hbird::model_names {

inline constexpr const char* kBody = "hummingbird";      // the vehicle
inline constexpr const char* kBallJoint = "stand_ball";  // its ball joint
inline constexpr std::array<const char*, 4> kRotors = {"rotor1", "rotor2",
                                                       "rotor3", "rotor4"};
// <numeric>: the rotor's moment of inertia about its axis (kg m^2).
inline constexpr const char* kRotorInertiaNumeric = "hbird_rotor_inertia_kgm2";

}  // namespace hbird::model_names

#endif  // HBIRD_PLANT_MODEL_NAMES_H_
