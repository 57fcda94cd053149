// One adaptive iteration (paper section 8.2): projection errors per direction, triangle errors, and the
// circumcentres of the m worst triangles as the next directions; with the stopping rules of a session.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/manifest.hpp"
#include "field/field.hpp"
#include "light/interpolation.hpp"
#include "mesh/triangulation.hpp"
#include "refine/error_model.hpp"
#include "sphere/direction_set.hpp"

namespace rf {

// Inner products <I_a, I_b> (a <= b, by id) of the images after region and box filter; kept between iterations.
using InnerProducts = std::map<std::pair<int, int>, double>;
json inner_to_json(const InnerProducts& p, const json& image_config);
// Reads a cache; an empty map if its image configuration (folder, region, box) is not `image_config`.
InnerProducts inner_from_json(const json& doc, const json& image_config);
// The previous iteration's inner products from `path` (rf/inner/1) when they are of the same images; when they are
// not, a note on stderr (every pair is then computed again: minutes, not seconds) and an empty map.
InnerProducts read_inner_cache(const std::string& path, const json& image_config, const std::string& tool);

// What a direction's error is (step 2 of section 8.2) and how a triangle's follows from its corners' (step 3).
enum class ErrorMeasure {
  projection,  // the paper's Eq. 7: residual after projection onto the span of the one-ring's images; sum of corners
  loo,         // leave-one-out: the interpolation's own prediction from the others (refine/leave_one_out.hpp)
  loo_area,    // leave-one-out, the corners' sum times the triangle's solid angle
  loo_area2,   // leave-one-out, the corners' sum times the square of the triangle's solid angle
  loo_fit,     // leave-one-out, a triangle's error as fitted to the session's earlier insertions (error_model.hpp)
};
ErrorMeasure parse_error_measure(const std::string& name);  // projection, loo, loo-area, loo-area2, loo-fit
std::string error_measure_name(ErrorMeasure m);

struct RefineOptions {
  ErrorMeasure measure = ErrorMeasure::loo_area2;
  Scheme scheme = Scheme::solid_angle;  // the interpolation whose prediction leave-one-out measures
  // The target lights' energy over each triangle (light_per_triangle, one vector per light), when the user knows what
  // the field will be relit in: with loo-area2, a weight from the lights' energy replaces the solid angle. Each light
  // l counts relative to its own estimated relit error E_l = sum_t e_t L_lt^2 (e_t: the triangle's corners' sum), so
  // that the ranking lowers the geometric mean of the relit errors, not the error of the brightest light: a
  // triangle's weight is sqrt(sum_l L_lt^2 / E_l) over the lights with E_l > 0. One light gives its energy times a
  // constant (a constant light of 1 ranks as loo-area2 itself). Empty: none.
  std::vector<std::vector<double>> lights;
  int m = 16;  // directions added per iteration
  // exploration: the `explore` largest triangles above the minimum circumradius (by the ranking's weight: the solid
  // angle, or the light's energy) are tried before the ranking, whatever their error; the tolerance and the spacing
  // rules apply to them as to the ranked ones, and one that fails them is not replaced
  int explore = 0;
  // explore auto: the count is set each iteration by what the previous iteration's insertions found (each one's
  // leave-one-out error now, times its triangle's weight to the ranking's power): one more than the previous count
  // when the explored ones found more on average than the ranked ones, one fewer when less; between 1 and m / 2,
  // starting from m / 4 (`exploration` is the set's refinement.exploration, which names the previous count and
  // insertions; null: none, the start)
  bool explore_auto = false;
  json exploration;
  double min_radius_rad = 2 * M_PI / 180;  // triangles with a smaller circumradius are not refined
  double tolerance = 0;                    // triangles whose error relative to their images' energy is below
                                           // this are modelled well enough (0: refine while anything is left)
  int budget = 0;                          // images at most (0: no limit)
  double plateau = 0;  // stop when the field's estimated relative error fell by less than this fraction ...
  int patience = 5;    // ... in each of this many iterations in a row
  // A replay source (refine-next --pool): each new direction is the source direction nearest the circumcentre among
  // those no direction of the set uses, inside the triangle's circumcircle; a triangle with none is not refinable
  // from this source. The pool's directions name their source_id (replay split).
  bool from_pool = false;
  DirectionSet pool;
  // loo-fit: the previous iteration's errors.json (its fit rows and insertions); null: none (the first iteration)
  json history;
  std::string images = "images";
  std::string analysis_cache;  // folder of the analysis cache (field/analysis_cache.hpp); "": none
  Roi roi;
  int box = 1;
};

struct Insertion {
  int id;
  Vec3 dir;
  std::array<int, 3> triangle_ids;
  double triangle_error, circumradius_rad;
  int rank;  // its triangle's place in the error ranking, 1 = the worst
  std::string note;
  int source_id = -1;                    // from a pool: the source direction taken ...
  Vec3 requested = Vec3::Constant(NAN);  // ... in place of this circumcentre
  std::array<double, 3> features{};      // loo-fit: its triangle's corner leave-one-out sum, solid angle, energy
  bool explored = false;                 // chosen for its size (RefineOptions::explore), not its error rank
  double weight = 0;                     // its triangle's ranking weight (solid angle, or the light's energy)
};

// explore auto: the count this iteration used and how it was set (previous < 0: the start; a mean is NaN when the
// previous iteration inserted none of its kind, and the count then stays)
struct Exploration {
  int k = 0, previous = -1;
  double explored_found = NAN, ranked_found = NAN;
};

struct RefineResult {
  DirectionSet next;
  std::vector<double> error, norm2;             // per direction of the set (its error, <I_i, I_i>)
  std::vector<Lambda> predicted_by;             // leave-one-out: the weights that predicted each direction
  std::vector<double> tri_error, tri_relative;  // per triangle: the ranking error; corners' error / corners' norm2
  std::vector<Insertion> inserted;
  // loo-fit: the rows the model was fitted to (the history's and its insertions' with the errors found now), and the
  // model (none while there are fewer than three iterations' insertions: ranked as loo-area2)
  std::vector<ErrorModelRow> fit_rows;
  std::optional<std::array<double, 4>> fit;
  Exploration exploration;  // explore auto
  std::vector<std::pair<std::array<int, 3>, std::string>> skipped;
  double total_error = 0, total_norm2 = 0;
  // The field's relative error as its own images estimate it, no reference needed: each direction's error and energy
  // weighted by its share of the solid angle (a third of its triangles'), sum(e_i A_i) / sum(|I_i|^2 A_i). With
  // leave-one-out it tracks the point-light relative SSE against held-out references at 1.3-7.7x (median 3.5) and
  // falls with it (bench-adaptive); the plateau rule reads it. The total error grows with the count of directions.
  // With target lights (lights non-empty) each direction is weighted by the square of its share of the lights' weight
  // (a third of its triangles'), sum(e_i L_i^2) / sum(|I_i|^2 L_i^2), as the light-aware ranking weighs triangles: the
  // relative error where the light is, which bench-light-aware's plateau lines measure against the relit error; it is
  // not the relit error itself (that is 8-2100x smaller at 256 and 512 images, median 99: errors of both signs cancel
  // in a relit sum).
  double estimate = 0;
  std::string stop;  // empty: go on
  int plateau_count = 0;
  long pairs_computed = 0, pairs_reused = 0;
  int images_read = 0, images_from_cache = 0;
};

// `previous_estimate` and `previous_plateau_count`: from the previous iteration's analysis (negative: none). Images are
// read in parallel, one per thread: the caller sets OpenEXR's own pool (set_exr_threads(0) keeps each read on its
// thread).
RefineResult refine(const DirectionSet& set, const Triangulation& tri, const RefineOptions& opt,
                    const InnerProducts& cache, InnerProducts& inner_out, double previous_estimate,
                    int previous_plateau_count);

// The analysis as errors.json holds it (rf/errors/1) but for set, triangulation, iteration and producer: each
// direction's error (and, for leave-one-out, what predicted it), each triangle's, the insertions and the skips.
// A replay source's pool (replay split): a set naming the source entry of each direction.
DirectionSet read_pool(const std::string& path);

json errors_to_json(const RefineResult& r, const Triangulation& tri, ErrorMeasure measure, bool explore_auto);
// explore auto: what the next iteration's refine-next reads from the set's refinement.exploration (the count used,
// and each insertion: explored or ranked, its triangle's weight)
json exploration_to_json(const RefineResult& r);
// What the refine-next that made a set recorded in it ("refinement"): the field's estimated relative error and the
// plateau count, for the plateau rule (estimate < 0: none, a first set or one an older build made: the count starts
// again), and explore auto's count and insertions (null: none, a first set or one made without auto).
struct PreviousAnalysis {
  double estimate = -1;
  int plateau_count = 0;
  json exploration;
};
PreviousAnalysis previous_analysis(const json& set_doc);
// loo-fit's history: the previous iteration's errors.json, checked to be the loo-fit analysis of iteration - 1.
json read_history(const std::string& path, int iteration);
// What inner products are computed from (rf/inner/1's "images"): the folder, the images' size (of the first, id
// first_id), the crop and the filter; a cache of other images is not used.
json inner_products_of(const RefineOptions& opt, int first_id);
// The next set as refine-next writes it, but for its producer: r.next with the analysis that chose it
// ("refinement": the measure, the totals, the plateau count, `light` when not null, explore auto's record) and the
// reason it stopped, if it did.
json next_set_json(const RefineResult& r, ErrorMeasure measure, bool explore_auto, const json& light);
// What the caches saved in a run (rf/refine-stats/1): pairs computed and reused, images read and from the analysis
// cache. A fact about the run, not the result, so not in errors.json (which is the same whether a run was
// interrupted or not).
json refine_stats_json(const RefineResult& r, size_t directions);

// refine-next's files: the set and its triangulation read, the previous inner products (may be missing), and the
// errors, inner products ("": none) and next set written.
struct RefineFiles {
  std::string set, tri, cache, errors, inner, next;
};
// Its outputs for a session that has ended (its set says "stopped"), in the order write_all renames them: errors
// with the reason and nothing analysed, the previous inner products passed on (the same set, so the same products:
// every iteration has its side outputs), and the same set again as the next iteration's.
std::vector<std::pair<std::string, std::string>> stopped_outputs(const json& set_doc, const RefineFiles& f,
                                                                 const json& producer);

}  // namespace rf
