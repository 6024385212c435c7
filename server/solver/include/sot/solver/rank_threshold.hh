// The numerical rank rule every solver of this library applies at each level.
#pragma once

namespace sot::solver {

/// Numerical rank rule shared by every solver of this library.
///
/// At level i, with J̃_i the Jacobian after the change of variable by the weight (J̃_i = J_i
/// when there is no weight), a direction of J̃_i P_{i-1} counts in the rank when its singular
/// value (or, for the QR-based solver, its pivot norm) exceeds
///     τ_i = kRelativeRankThreshold · ‖J̃_i‖_F.
/// Directions at or under τ_i are treated as exactly zero, both in the damped velocity update
/// and in the projector update, so that P_i stays an orthogonal projector.
inline constexpr double kRelativeRankThreshold = 1e-8;

}  // namespace sot::solver
