// Where floating-point round-off ends and a result begins, for error norms.
#ifndef HBIRD_BASE_ROUND_OFF_H_
#define HBIRD_BASE_ROUND_OFF_H_

namespace hbird {

// An error 2-norm below this in every trial, on a channel whose reference
// is zero, is floating-point round-off (yaw under a roll/pitch reference is
// about 1e-15 rad), not a result: a log axis would stretch down to it and a
// ratio over it means nothing. Six decades below the smallest error the
// paper reports (about 1e-1 rad) and far below any stand's resolution.
inline constexpr double kRoundOffErrorRad = 1e-9;

}  // namespace hbird

#endif  // HBIRD_BASE_ROUND_OFF_H_
