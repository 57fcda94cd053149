// refine-next --error loo-fit: a triangle's error as the session's own insertions measured it. Each earlier insertion
// is a row: its triangle's corner leave-one-out sum, solid angle and corner energy when it was chosen, and the error
// the new direction then had (its leave-one-out error one iteration later: the field's error there before it was
// taken). log(error) is fitted as c0 + c1 log(loo) + c2 log(solid angle) + c3 log(energy), each slope >= 0 (a
// triangle does not get better for worse, larger or brighter corners), and a triangle ranks by the predicted error
// at its circumcentre times its solid angle. loo-area2 is the special case c1 = 1, c2 = 1, c3 = 0.
#pragma once
#include <array>
#include <optional>
#include <vector>

namespace rf {

struct ErrorModelRow {
  double loo, solid_angle, energy, found;  // the triangle's features when chosen; the error the insertion found
};

// Least squares in the logs with the slopes held >= 0 (exact: every subset of free slopes is solved, the best
// feasible kept; ties go to the first subset in a fixed order). Rows with a value <= 0 are left out. No model when
// fewer than `min_rows` rows remain.
std::optional<std::array<double, 4>> fit_error_model(const std::vector<ErrorModelRow>& rows, size_t min_rows);

// The ranking error of a triangle under the model: exp(c0) loo^c1 solid_angle^c2 energy^c3 * solid_angle.
double model_error(const std::array<double, 4>& c, double loo, double solid_angle, double energy);

}  // namespace rf
