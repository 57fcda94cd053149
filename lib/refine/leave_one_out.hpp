// The leave-one-out error of a direction: how badly the rendering's own interpolation (section 6, Appendix A)
// predicts its image from the others, ||I_i - sum_k lambda_k(w_i) I_k||^2 with lambda taken in the triangulation
// of the set without i. Unlike the projection of Eq. 7, whose free coefficients forgive any change of brightness
// between neighbours, this is the error relighting makes at w_i when the image is missing.
#pragma once
#include <functional>

#include "light/interpolation.hpp"
#include "mesh/triangulation.hpp"

namespace rf {

// lambda at direction i of the triangulation without i (vertex indices of t; i never among them).
// Only i's one-ring changes when i is removed: the hole is re-triangulated by the faces of the hull of the ring
// (and the guardian below the horizon, for a boundary vertex) that i sees; the face the ray to w_i crosses gives
// lambda (Eq. 11 or planar); a face with the guardian means w_i lies outside the new T, and the arc rule between
// the new boundary neighbours applies (Eq. 12-13), as in weights. Co-circular rings (several valid faces): the
// face whose sorted vertex ids are smallest, so the choice does not depend on the order of the input.
Lambda leave_one_out_lambda(const Triangulation& t, int i, Scheme scheme);

// ||I_i - sum_k lambda_k I_k||^2 from inner products: <I_i,I_i> - 2 sum lambda_k <I_k,I_i> + sum lambda_k lambda_j
// <I_k,I_j>, clamped at 0. ip(a, b) = <I_a, I_b> by vertex index. Rounding: the terms are at most about
// <I_i,I_i> + max_k <I_k,I_k>, so the result is within a few 1e-16 of that sum (plus the inner products' own error).
double leave_one_out_error(const Lambda& l, int i, const std::function<double(int, int)>& ip);

}  // namespace rf
