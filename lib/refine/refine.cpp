#include "refine/refine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <set>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/manifest.hpp"
#include "core/threads.hpp"
#include "field/analysis_cache.hpp"
#include "field/field.hpp"
#include "image/exr.hpp"
#include "refine/leave_one_out.hpp"
#include "refine/projection.hpp"

namespace rf {

json inner_to_json(const InnerProducts& p, const json& config) {
  json pairs = json::array();
  for (const auto& [k, v] : p) pairs.push_back(json::array({k.first, k.second, v}));
  json doc{{"schema", schema_id("inner")}, {"images", config}};
  doc["pairs"] = std::move(pairs);  // moved in: an initializer list copies every value
  return doc;
}

InnerProducts inner_from_json(const json& doc, const json& config) {
  InnerProducts p;
  if (doc.value("images", json()) != config) return p;
  for (const auto& e : doc["pairs"]) p[{e[0].get<int>(), e[1].get<int>()}] = e[2].get<double>();
  return p;
}

InnerProducts read_inner_cache(const std::string& path, const json& config, const std::string& tool) {
  const json doc = read_manifest(path, "inner");
  InnerProducts p = inner_from_json(doc, config);
  if (p.empty() && !doc["pairs"].empty())
    std::fprintf(stderr, "%s: %s: note: its inner products are of other images (%s, not %s); computing them again\n",
                 tool.c_str(), path.c_str(), doc.value("images", json()).dump().c_str(), config.dump().c_str());
  return p;
}

ErrorMeasure parse_error_measure(const std::string& name) {
  if (name == "projection") return ErrorMeasure::projection;
  if (name == "loo") return ErrorMeasure::loo;
  if (name == "loo-area") return ErrorMeasure::loo_area;
  if (name == "loo-area2") return ErrorMeasure::loo_area2;
  if (name == "loo-fit") return ErrorMeasure::loo_fit;
  throw Error("", "error", "is \"" + name + "\"; expected projection, loo, loo-area, loo-area2 or loo-fit");
}

std::string error_measure_name(ErrorMeasure m) {
  switch (m) {
    case ErrorMeasure::projection: return "projection";
    case ErrorMeasure::loo: return "loo";
    case ErrorMeasure::loo_area: return "loo-area";
    case ErrorMeasure::loo_area2: return "loo-area2";
    case ErrorMeasure::loo_fit: return "loo-fit";
  }
  return "";
}

namespace {

// The images each missing pair needs, held whole (mapped) or streamed: every pair between two images needs one of
// them held, and the other is streamed a block at a time (stream_inner_products: on this project's virtual machines
// about a third of the cost of mapping it). The held images are a vertex cover of the pairs, taken greedily by the
// most pairs still uncovered (the lower id on a tie): at an adaptive iteration the new images and a few others.
std::set<int> held_images(const std::vector<std::pair<int, int>>& missing) {
  std::map<int, std::set<int>> partners;
  for (const auto& [a, b] : missing)
    if (a != b) partners[a].insert(b), partners[b].insert(a);
  std::set<int> held;
  for (;;) {
    int best = -1;
    size_t most = 0;
    for (const auto& [id, p] : partners)
      if (p.size() > most) best = id, most = p.size();
    if (best < 0) return held;
    held.insert(best);
    for (int other : partners[best]) partners[other].erase(best);
    partners[best].clear();
  }
}

// inner[p] for every missing pair p, each the same number whichever image was held or streamed.
void compute_pairs(const std::vector<std::pair<int, int>>& missing, const RefineOptions& opt, InnerProducts& inner,
                   RefineResult& r) {
  std::set<int> ids;
  for (const auto& [a, b] : missing) ids.insert(a), ids.insert(b);
  const std::set<int> held = held_images(missing);
  // each pair is computed by its streamed image if it has one, else by its first image's group (missing is sorted)
  std::vector<size_t> held_pairs;
  std::map<int, std::vector<size_t>> by_streamed;
  for (size_t k = 0; k < missing.size(); ++k) {
    const auto [a, b] = missing[k];
    if (!held.count(a))
      by_streamed[a].push_back(k);
    else if (!held.count(b))
      by_streamed[b].push_back(k);
    else
      held_pairs.push_back(k);
  }
  const Image like = read_exr_header(image_path(opt.images, *ids.begin()));  // the size and kernel checked against
  const std::vector<int> list(held.begin(), held.end());
  std::vector<AnalysisImage> read(list.size());
  std::vector<char> hits(list.size(), 0);
  const int threads = thread_count();
  in_batches(list.size(), threads, [&](size_t j) {
    bool hit = false;
    read[j] = read_analysis_image(image_path(opt.images, list[j]), &like, opt.roi, opt.box, opt.analysis_cache, &hit);
    hits[j] = hit;
  });
  std::map<int, const AnalysisImage*> imgs;
  for (size_t j = 0; j < list.size(); ++j) imgs[list[j]] = &read[j], r.images_from_cache += hits[j];
  r.images_read = static_cast<int>(ids.size());
  std::vector<size_t> group{0};  // held_pairs by their first image: each group one pass over that image
  for (size_t k = 1; k < held_pairs.size(); ++k)
    if (missing[held_pairs[k]].first != missing[held_pairs[k - 1]].first) group.push_back(k);
  group.push_back(held_pairs.size());
  if (held_pairs.empty()) group.clear();
  const std::vector<std::pair<int, std::vector<size_t>>> streamed(by_streamed.begin(), by_streamed.end());
  std::vector<double> values(missing.size());
  std::vector<char> streamed_hits(streamed.size(), 0);
  const size_t stripes = static_cast<size_t>(threads);
  in_batches(stripes, threads, [&](size_t t) {  // one stripe of the groups and of the streamed images per thread
    for (size_t g = t; g + 1 < group.size(); g += stripes) {
      std::vector<const AnalysisImage*> partners;
      std::vector<double> out(group[g + 1] - group[g]);
      for (size_t k = group[g]; k < group[g + 1]; ++k) partners.push_back(imgs.at(missing[held_pairs[k]].second));
      inner_products(*imgs.at(missing[held_pairs[group[g]]].first), partners, out.data());
      for (size_t k = group[g]; k < group[g + 1]; ++k) values[held_pairs[k]] = out[k - group[g]];
    }
    for (size_t j = t; j < streamed.size(); j += stripes) {
      const auto& [id, pairs] = streamed[j];
      std::vector<const AnalysisImage*> partners;
      std::vector<size_t> to;
      size_t self = missing.size();
      for (size_t k : pairs) {
        const int other = missing[k].first == id ? missing[k].second : missing[k].first;
        if (other == id)
          self = k;
        else
          partners.push_back(imgs.at(other)), to.push_back(k);
      }
      std::vector<double> out(partners.size());
      double own = 0;
      const std::string path = image_path(opt.images, id);
      const bool hit = stream_inner_products(path, &like, opt.roi, opt.box, opt.analysis_cache, partners, out.data(),
                                             self < missing.size() ? &own : nullptr);
      if (!hit) {  // no entry (or a stale one): the image decoded (and its entry written), or what is wrong named
        const AnalysisImage img = read_analysis_image(path, &like, opt.roi, opt.box, opt.analysis_cache);
        inner_products(img, partners, out.data());
        if (self < missing.size()) own = inner_product(img, img);
      }
      streamed_hits[j] = hit;
      for (size_t k = 0; k < to.size(); ++k) values[to[k]] = out[k];
      if (self < missing.size()) values[self] = own;
    }
  });
  for (const char h : streamed_hits) r.images_from_cache += h;
  for (size_t k = 0; k < missing.size(); ++k) inner[missing[k]] = values[k];
}

}  // namespace

RefineResult refine(const DirectionSet& set, const Triangulation& tri, const RefineOptions& opt,
                    const InnerProducts& cache, InnerProducts& inner, double previous_estimate, int previous_plateau) {
  const int n = static_cast<int>(tri.ids.size());
  if (tri.ids != set.ids) throw Error("", "triangulation", "is not the triangulation of this set (its ids differ)");
  for (int i = 0; i < n; ++i)
    if (!((tri.dirs[i] - set.dirs[i]).norm() < 1e-9))
      throw Error("", "triangulation",
                  "is not the triangulation of this set (direction " + std::to_string(set.ids[i]) +
                      " differs; run triangulate again)");
  if (!opt.lights.empty() && opt.measure != ErrorMeasure::loo_area2)
    throw Error("", "light", "a target light needs --error loo-area2");
  for (const auto& l : opt.lights)
    if (l.size() != tri.tris.size()) throw Error("", "light", "a target light needs one energy per triangle");
  RefineResult r;
  r.next = set;
  r.next.iteration = set.iteration + 1;

  // 1. The inner products each direction needs: Eq. 7, all pairs within {i} and its one-ring; leave-one-out, the
  // pairs within {i} and the (at most 3) directions that predict it.
  const bool loo = opt.measure != ErrorMeasure::projection;
  if (loo) {
    r.predicted_by.resize(n);
    for (int i = 0; i < n; ++i) r.predicted_by[i] = leave_one_out_lambda(tri, i, opt.scheme);
  }
  std::set<std::pair<int, int>> needed;
  for (int i = 0; i < n; ++i) {
    std::vector<int> s;
    if (loo) {
      for (int v : r.predicted_by[i].v)
        if (v >= 0) s.push_back(v);
    } else {
      s = tri.one_rings[i];
    }
    s.push_back(i);
    for (int a : s)
      for (int b : s) {
        const int ia = tri.ids[a], ib = tri.ids[b];
        if (ia <= ib) needed.insert({ia, ib});
      }
  }
  std::vector<std::pair<int, int>> missing;
  for (const auto& p : needed) {
    auto it = cache.find(p);
    if (it != cache.end()) {
      inner[p] = it->second;
      ++r.pairs_reused;
    } else {
      missing.push_back(p);
    }
  }
  r.pairs_computed = static_cast<long>(missing.size());
  // 2. Read only the images the missing pairs involve (a few per new direction), in parallel.
  if (!missing.empty() && !opt.analysis_cache.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.analysis_cache, ec);
    if (ec) throw Error(opt.analysis_cache, "", "cannot create the analysis cache folder: " + ec.message());
  }
  if (!missing.empty()) compute_pairs(missing, opt, inner, r);
  auto ip = [&](int a, int b) {
    return inner.at({std::min(tri.ids[a], tri.ids[b]), std::max(tri.ids[a], tri.ids[b])});
  };

  // 3. The error of every direction: leave-one-out, or the projection onto its one-ring (Eq. 7).
  auto projection = [&](int i) {
    const auto& ring = tri.one_rings[i];
    const int k = static_cast<int>(ring.size());
    Eigen::MatrixXd G(k, k);
    Eigen::VectorXd b(k);
    for (int a = 0; a < k; ++a) {
      b(a) = ip(ring[a], i);
      for (int c = 0; c < k; ++c) G(a, c) = ip(ring[a], ring[c]);
    }
    return projection_error(G, b, ip(i, i)).error;
  };
  r.error.resize(n), r.norm2.resize(n);
  for (int i = 0; i < n; ++i) {
    r.norm2[i] = ip(i, i);
    r.error[i] = loo ? leave_one_out_error(r.predicted_by[i], i, ip) : projection(i);
    r.total_error += r.error[i];
    r.total_norm2 += r.norm2[i];
  }
  // 4. Triangle error = the sum of its corners' errors (step 3), times its solid angle (or its square) when asked.
  const int nt = static_cast<int>(tri.tris.size());
  r.tri_error.resize(nt), r.tri_relative.resize(nt);
  const bool fit = opt.measure == ErrorMeasure::loo_fit;
  const int area_power = opt.measure == ErrorMeasure::loo_area           ? 1
                         : opt.measure == ErrorMeasure::loo_area2 || fit ? 2
                                                                         : 0;
  // Relative error (for the tolerance): Eq. 7's residual is a part of its corners' own energy; a leave-one-out error
  // is compared with the field's mean image energy, so that dark images (grazing light on a diffuse surface) with
  // tiny absolute errors count as done.
  const double mean_norm2 = n > 0 ? r.total_norm2 / n : 0;
  // and the field's estimated relative error: each direction weighted by a third of its triangles' solid angle (with
  // target lights, by the square of a third of their weights: what the light-aware ranking weighs)
  std::vector<double> share(n, 0.0), weights(nt), corner_error(nt, 0.0);
  for (int t = 0; t < nt; ++t)
    for (int v : tri.tris[t]) corner_error[t] += r.error[v];
  if (opt.lights.empty()) {
    for (int t = 0; t < nt; ++t)
      weights[t] = solid_angle(tri.dirs[tri.tris[t][0]], tri.dirs[tri.tris[t][1]], tri.dirs[tri.tris[t][2]]);
  } else {  // each light relative to its estimated relit error (RefineOptions::lights)
    std::vector<double> w2(nt, 0.0);
    for (const auto& L : opt.lights) {
      double relit = 0;
      for (int t = 0; t < nt; ++t) relit += corner_error[t] * L[t] * L[t];
      if (relit > 0)
        for (int t = 0; t < nt; ++t) w2[t] += L[t] * L[t] / relit;
    }
    for (int t = 0; t < nt; ++t) weights[t] = std::sqrt(w2[t]);
  }
  std::vector<std::array<double, 3>> features(fit ? nt : 0);  // loo-fit: corner error sum, solid angle, corner energy
  for (int t = 0; t < nt; ++t) {
    const double e = corner_error[t], weight = weights[t];
    double s = 0;
    for (int v : tri.tris[t]) s += r.norm2[v];
    if (fit) features[t] = {e, weight, s};
    if (loo) s = 3 * mean_norm2;
    r.tri_relative[t] = s > 0 ? e / s : 0;
    for (int v : tri.tris[t]) share[v] += weight / 3;
    r.tri_error[t] = e * std::pow(weight, area_power);
  }
  // each direction's place by id: loo-fit and explore auto look up the previous iteration's insertions
  std::map<int, int> index_of;
  for (int i = 0; i < n; ++i) index_of[tri.ids[i]] = i;
  // loo-fit: each insertion of the previous iteration found the error its new direction now has (its leave-one-out
  // error: the field's error there before it was taken); with the earlier rows, the model ranks the triangles
  if (fit) {
    if (opt.history.is_object()) {
      for (const auto& row : opt.history.value("fit", json::object()).value("rows", json::array()))
        r.fit_rows.push_back({row[0].get<double>(), row[1].get<double>(), row[2].get<double>(), row[3].get<double>()});
      for (const auto& ins : opt.history["inserted"]) {
        const auto it = index_of.find(ins["id"].get<int>());
        if (it == index_of.end() || !ins.contains("features")) continue;
        const auto f = ins["features"].get<std::array<double, 3>>();
        r.fit_rows.push_back({f[0], f[1], f[2], r.error[it->second]});
      }
    }
    r.fit = fit_error_model(r.fit_rows, 3 * static_cast<size_t>(opt.m));
    if (r.fit)
      for (int t = 0; t < nt; ++t) r.tri_error[t] = model_error(*r.fit, features[t][0], features[t][1], features[t][2]);
  }
  const int share_power = opt.lights.empty() ? 1 : 2;
  double weighted_error = 0, weighted_norm2 = 0;
  for (int i = 0; i < n; ++i) {
    const double w = std::pow(share[i], share_power);
    weighted_error += r.error[i] * w, weighted_norm2 += r.norm2[i] * w;
  }
  r.estimate = weighted_norm2 > 0 ? weighted_error / weighted_norm2 : 0;

  // explore auto: the count moves by one toward the kind of insertion that found more in the previous iteration
  int explore = opt.explore;
  if (opt.explore_auto) {
    const int hi = opt.m / 2, lo = std::min(1, hi);
    Exploration& x = r.exploration;
    x.k = std::clamp(opt.m / 4, lo, hi);
    if (opt.exploration.is_object()) {
      double sum[2] = {0, 0};
      int count[2] = {0, 0};
      for (const auto& ins : opt.exploration["insertions"]) {
        const auto it = index_of.find(ins["id"].get<int>());
        if (it == index_of.end()) continue;
        const int kind = ins["explored"].get<bool>() ? 1 : 0;
        sum[kind] += r.error[it->second] * std::pow(ins["weight"].get<double>(), area_power), ++count[kind];
      }
      x.previous = opt.exploration["k"].get<int>();
      if (count[1] > 0) x.explored_found = sum[1] / count[1];
      if (count[0] > 0) x.ranked_found = sum[0] / count[0];
      const int step = count[0] > 0 && count[1] > 0 ? (x.explored_found > x.ranked_found)   ? 1
                                                      : (x.explored_found < x.ranked_found) ? -1
                                                                                            : 0
                                                    : 0;
      x.k = std::clamp(x.previous + step, lo, hi);
    }
    explore = x.k;
  }
  // 5. Stopping rules that need no insertion.
  if (previous_estimate >= 0 && opt.plateau > 0) {
    const bool flat = previous_estimate > 0 ? (previous_estimate - r.estimate) / previous_estimate < opt.plateau : true;
    r.plateau_count = flat ? previous_plateau + 1 : 0;
    if (r.plateau_count >= opt.patience) {
      r.stop = "error plateau: the field's estimated relative error fell by less than " + std::to_string(opt.plateau) +
               " in " + std::to_string(opt.patience) + " iterations in a row";
      return r;
    }
  }
  int room = opt.m;
  if (opt.budget > 0) room = std::min(room, opt.budget - n);
  if (room <= 0) {
    r.stop = "budget of " + std::to_string(opt.budget) + " images reached";
    return r;
  }

  // 6. The circumcentres of the worst triangles (step 4).
  std::vector<int> order(nt);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r.tri_error[a] > r.tri_error[b]; });
  int next_id = set.ids.empty() ? 0 : *std::max_element(set.ids.begin(), set.ids.end()) + 1;
  const std::string kernel = set.kernels.empty() ? "" : set.kernels[0];
  auto ids_of = [&](int t) {
    return std::array<int, 3>{tri.ids[tri.tris[t][0]], tri.ids[tri.tris[t][1]], tri.ids[tri.tris[t][2]]};
  };
  int refinable = 0;
  // a pool's directions that no direction of the set is (by source id)
  std::vector<char> pool_open;
  if (opt.from_pool) {
    std::set<int> used;
    for (size_t i = 0; i < set.ids.size(); ++i)
      if (set.source_id(i) >= 0) used.insert(set.source_id(i));
    for (size_t k = 0; k < opt.pool.ids.size(); ++k)
      pool_open.push_back(opt.pool.source_id(k) >= 0 && !used.count(opt.pool.source_id(k)) &&
                          opt.pool.dirs[k].z() >= 0);
  }
  // One triangle's circumcentre (or the pool's nearest unused direction) inserted, or why it was passed over.
  std::vector<char> tried(nt, 0);
  auto try_insert = [&](int t, int rank, bool explored) {
    tried[t] = 1;
    auto skip = [&](const std::string& why) {
      r.skipped.push_back({ids_of(t), why});
      return false;
    };
    const double radius = tri.circumradius_rad[t];
    if (radius < opt.min_radius_rad) return skip("circumradius below the minimum");
    if (r.tri_relative[t] < opt.tolerance || r.tri_error[t] <= 0) return skip("error below the tolerance");
    Vec3 c = tri.circumcentre[t];
    std::string note;
    const double gap = std::max(opt.min_radius_rad, 0.5 * radius);
    auto far_from_set = [&](const Vec3& d) {
      for (const Vec3& e : set.dirs)
        if (angle_between(e, d) < 0.5 * opt.min_radius_rad) return false;
      return true;
    };
    if (opt.from_pool) {  // the unused source direction nearest the circumcentre (on the horizon if below it), inside
                          // the circumcircle
      Vec3 asked = c;
      if (asked.z() < 0) asked.z() = 0, asked.normalize();
      int best = -1;
      double best_angle = M_PI;
      for (size_t k = 0; k < pool_open.size(); ++k) {
        if (!pool_open[k] || angle_between(opt.pool.dirs[k], c) >= radius) continue;
        const double a = angle_between(opt.pool.dirs[k], asked);
        if (a >= best_angle) continue;
        bool clear = far_from_set(opt.pool.dirs[k]);
        for (const auto& ins : r.inserted) clear = clear && angle_between(ins.dir, opt.pool.dirs[k]) >= gap;
        if (clear) best = static_cast<int>(k), best_angle = a;
      }
      if (best < 0) return skip("no unused source direction inside its circumcircle");
      ++refinable;
      pool_open[best] = 0;
      r.inserted.push_back({next_id++, opt.pool.dirs[best], ids_of(t), r.tri_error[t], radius, rank,
                            "source direction " + std::to_string(opt.pool.source_ids[best]), opt.pool.source_ids[best],
                            asked});
    } else {
      ++refinable;
      if (c.z() < 0) {  // a circumcentre below the horizon moves up onto it: the rig lights the upper hemisphere
        c.z() = 0;
        c.normalize();
        note = "circumcentre below the horizon, moved onto it";
      }
      // Too close to a direction inserted in this iteration (the circumcentres of neighbouring, nearly co-circular
      // triangles nearly coincide) or, after moving onto the horizon, to an existing one: take the next triangle.
      for (const auto& ins : r.inserted)
        if (angle_between(ins.dir, c) < gap)
          return skip("circumcentre close to new direction " + std::to_string(ins.id));
      if (!far_from_set(c)) return skip("circumcentre close to an existing direction");
      bool inside = true;
      for (int e = 0; e < 3; ++e) {
        const Vec3& a = tri.dirs[tri.tris[t][e]];
        const Vec3& b = tri.dirs[tri.tris[t][(e + 1) % 3]];
        inside = inside && a.cross(b).dot(c) >= 0;
      }
      if (!inside && note.empty()) note = "circumcentre outside its triangle";
      r.inserted.push_back({next_id++, c, ids_of(t), r.tri_error[t], radius, rank, note});
    }
    if (fit) r.inserted.back().features = features[t];
    r.inserted.back().explored = explored;
    r.inserted.back().weight = weights[t];
    return true;
  };
  // Exploration first: the `explore` largest triangles above the minimum circumradius (by the ranking's weight: solid
  // angle, or the light's energy) are tried before the ranking, whatever their error (the tolerance and the spacing
  // rules still apply). Leave-one-out is measured at the corners; what lies inside a large triangle whose corners
  // predict each other well (a highlight no corner sees) it cannot know.
  if (explore > 0) {
    std::vector<int> rank_of(nt), by_size(nt);
    for (int k = 0; k < nt; ++k) rank_of[order[k]] = k + 1;
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return weights[a] > weights[b]; });
    for (int k = 0, left = explore; k < nt && left > 0 && static_cast<int>(r.inserted.size()) < room; ++k)
      if (tri.circumradius_rad[by_size[k]] >= opt.min_radius_rad)
        try_insert(by_size[k], rank_of[by_size[k]], true), --left;
  }
  for (int rank = 0; rank < nt && static_cast<int>(r.inserted.size()) < room; ++rank)
    if (!tried[order[rank]]) try_insert(order[rank], rank + 1, false);
  r.next.source_ids.resize(set.ids.size(), -1);
  r.next.requested.resize(set.ids.size(), Vec3::Constant(NAN));
  for (const auto& ins : r.inserted) {
    r.next.source_ids.push_back(ins.source_id);
    r.next.requested.push_back(ins.requested);
    r.next.ids.push_back(ins.id);
    r.next.dirs.push_back(ins.dir);
    r.next.kernels.push_back(kernel);
    r.next.inserted.push_back(r.next.iteration);
  }
  // The paper stopped the bottle once fewer than m directions could be inserted; here the last few are inserted
  // too, and the session stops when none can be (the next iteration may find new work around them).
  if (r.inserted.empty())
    r.stop = refinable == 0
                 ? opt.from_pool
                       ? "no triangle left to refine from this source (below the minimum circumradius, "
                         "the error tolerance, or no unused source direction inside its circumcircle)"
                       : "no triangle left to refine (all below the minimum circumradius or the error tolerance)"
                 : "no circumcentre far enough from the directions there are";
  else if (opt.budget > 0 && static_cast<int>(r.next.ids.size()) >= opt.budget)
    r.stop = "budget of " + std::to_string(opt.budget) + " images reached";
  return r;
}

DirectionSet read_pool(const std::string& path) {
  DirectionSet pool = read_set(path);
  for (size_t k = 0; k < pool.ids.size(); ++k)
    if (pool.source_id(k) < 0)
      throw Error(path, "directions[" + std::to_string(k) + "].source_id",
                  "is missing: a pool names the source entry of each direction (replay split writes one)");
  return pool;
}

std::vector<std::pair<std::string, std::string>> stopped_outputs(const json& set_doc, const RefineFiles& f,
                                                                 const json& producer) {
  json errors{{"schema", schema_id("errors")},
              {"directions", json::array()},
              {"triangles", json::array()},
              {"inserted", json::array()},
              {"skipped", json::array()},
              {"total_error", 0},
              {"total_norm2", 0},
              {"stop", set_doc["stopped"]},
              {"set", f.set},
              {"triangulation", f.tri},
              {"iteration", set_doc.value("iteration", 0)}};
  json next = set_doc;
  next["iteration"] = set_doc.value("iteration", 0) + 1;
  next["producer"] = producer;
  std::vector<std::pair<std::string, std::string>> files{{f.errors, manifest_text(f.errors, errors, "errors")}};
  if (!f.inner.empty() && !f.cache.empty() && file_exists(f.cache))
    files.emplace_back(f.inner, manifest_text(f.inner, read_manifest(f.cache, "inner"), "inner"));
  files.emplace_back(f.next, manifest_text(f.next, next, "set"));
  return files;
}

PreviousAnalysis previous_analysis(const json& set_doc) {
  PreviousAnalysis p;
  if (!set_doc.contains("refinement")) return p;
  const json& ref = set_doc["refinement"];
  if (ref.contains("estimated_relative_error")) {
    p.estimate = ref["estimated_relative_error"].get<double>();
    p.plateau_count = ref["plateau_count"].get<int>();
  }
  p.exploration = ref.value("exploration", json());
  return p;
}

json read_history(const std::string& path, int iteration) {
  json h = read_manifest(path, "errors");
  if (h.value("iteration", -1) != iteration - 1 || h.value("error", "") != "loo-fit")
    throw Error(path, "",
                "is not the loo-fit analysis of iteration " + std::to_string(iteration - 1) +
                    " (give the previous iteration's errors.json of this session)");
  return h;
}

json inner_products_of(const RefineOptions& opt, int first_id) {
  const auto [w, h] = exr_size(image_path(opt.images, first_id));
  return {{"folder", opt.images},
          {"size", {w, h}},
          {"roi", {opt.roi.x, opt.roi.y, opt.roi.w, opt.roi.h}},
          {"box", opt.box}};
}

json next_set_json(const RefineResult& r, ErrorMeasure measure, bool explore_auto, const json& light) {
  json next = set_to_json(r.next);
  next["refinement"] = {{"error", error_measure_name(measure)},
                        {"total_error", r.total_error},
                        {"estimated_relative_error", r.estimate},
                        {"plateau_count", r.plateau_count}};
  if (!light.is_null()) next["refinement"]["light"] = light;
  if (explore_auto) next["refinement"]["exploration"] = exploration_to_json(r);
  if (!r.stop.empty()) next["stopped"] = r.stop;
  return next;
}

json refine_stats_json(const RefineResult& r, size_t directions) {
  return {{"schema", schema_id("refine-stats")},      {"pairs_computed", r.pairs_computed},
          {"pairs_reused", r.pairs_reused},           {"images_read", r.images_read},
          {"images_from_cache", r.images_from_cache}, {"directions", directions}};
}

json exploration_to_json(const RefineResult& r) {
  json ins = json::array();
  for (const auto& x : r.inserted) ins.push_back({{"id", x.id}, {"explored", x.explored}, {"weight", x.weight}});
  return {{"k", r.exploration.k}, {"insertions", ins}};
}

json errors_to_json(const RefineResult& r, const Triangulation& tri, ErrorMeasure measure, bool explore_auto) {
  json dirs = json::array(), tris = json::array(), ins = json::array(), skip = json::array();
  for (size_t i = 0; i < tri.ids.size(); ++i) {
    json d{{"id", tri.ids[i]}, {"error", r.error[i]}, {"norm2", r.norm2[i]}};
    if (!r.predicted_by.empty()) {  // leave-one-out: the directions and weights that predicted this one
      json from = json::array(), lambda = json::array();
      for (int c = 0; c < 3; ++c)
        if (r.predicted_by[i].v[c] >= 0)
          from.push_back(tri.ids[r.predicted_by[i].v[c]]), lambda.push_back(r.predicted_by[i].w[c]);
      d["predicted_from"] = std::move(from), d["lambda"] = std::move(lambda);
    }
    dirs.push_back(std::move(d));
  }
  for (size_t t = 0; t < tri.tris.size(); ++t)
    tris.push_back({{"ids", {tri.ids[tri.tris[t][0]], tri.ids[tri.tris[t][1]], tri.ids[tri.tris[t][2]]}},
                    {"error", r.tri_error[t]},
                    {"relative", r.tri_relative[t]},
                    {"circumradius_rad", tri.circumradius_rad[t]}});
  for (const auto& x : r.inserted) {
    json e{{"id", x.id},
           {"theta_rad", theta_of(x.dir)},
           {"phi_rad", phi_of(x.dir)},
           {"triangle", x.triangle_ids},
           {"triangle_error", x.triangle_error},
           {"circumradius_rad", x.circumradius_rad},
           {"rank", x.rank},
           {"note", x.note}};
    if (x.source_id >= 0)  // from a pool: the source direction, and how far the circumcentre is
      e["source_id"] = x.source_id, e["circumcentre_angle_rad"] = angle_between(x.requested, x.dir);
    if (measure == ErrorMeasure::loo_fit) e["features"] = x.features;
    if (x.explored) e["explored"] = true;
    ins.push_back(std::move(e));
  }
  for (const auto& [t, why] : r.skipped) skip.push_back({{"triangle", t}, {"reason", why}});
  json out{{"schema", schema_id("errors")},
           {"error", error_measure_name(measure)},
           {"total_error", r.total_error},
           {"total_norm2", r.total_norm2},
           {"estimated_relative_error", r.estimate},
           {"plateau_count", r.plateau_count},
           {"stop", r.stop.empty() ? json(nullptr) : json(r.stop)}};
  // the arrays moved in, not copied (an initializer list copies every value)
  out["directions"] = std::move(dirs), out["triangles"] = std::move(tris);
  out["inserted"] = std::move(ins), out["skipped"] = std::move(skip);
  if (explore_auto) {
    const auto& x = r.exploration;
    auto mean = [](double v) { return std::isnan(v) ? json(nullptr) : json(v); };
    out["exploration"] = {{"k", x.k},
                          {"previous_k", x.previous < 0 ? json(nullptr) : json(x.previous)},
                          {"found", {{"explored", mean(x.explored_found)}, {"ranked", mean(x.ranked_found)}}}};
  }
  if (measure == ErrorMeasure::loo_fit) {
    json rows = json::array();
    for (const auto& x : r.fit_rows) rows.push_back({x.loo, x.solid_angle, x.energy, x.found});
    out["fit"] = {{"rows", rows}, {"coefficients", r.fit ? json(*r.fit) : json(nullptr)}};
  }
  return out;
}

}  // namespace rf
