#include "capture/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/files.hpp"
#include "field/field.hpp"

namespace rf {

namespace {

struct Option {
  int head;
  double pan, tilt, brightness;
};

// Every head that reaches d with at least half the best head's brightness (a darker head would cost exposure).
std::vector<Option> options(const RigCalibration& c, const Rig& rig, const Vec3& d, size_t index) {
  std::vector<Option> out;
  double best = 0;
  for (int h = 0; h < static_cast<int>(c.heads.size()); ++h) {
    const Aim a = aim_with(c, d, h);
    if (a.head < 0) continue;
    int rh = 0;
    while (rh < static_cast<int>(rig.heads.size()) && rig.heads[rh].name != c.heads[h]) ++rh;
    if (rh == static_cast<int>(rig.heads.size())) continue;
    out.push_back({rh, a.pan_deg, a.tilt_deg, a.brightness});
    best = std::max(best, a.brightness);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [&](const Option& o) { return o.brightness < 0.5 * best; }),
            out.end());
  if (out.empty())
    throw Error("", "directions[" + std::to_string(index) + "]",
                "no head reaches theta " + std::to_string(theta_of(d) * 180 / M_PI) + " degrees");
  return out;
}

double move(const Rig& rig, const std::vector<HeadState>& at, const Option& o) {
  HeadState to;
  to.pan_deg = o.pan, to.tilt_deg = o.tilt;
  return travel_s(rig.heads[o.head], at[o.head], to);
}

// The shots of a sequence of (direction, option), with each head's position carried along.
std::vector<PlanShot> replay(const Rig& rig, const std::vector<std::pair<int, Option>>& seq, const RigState& start) {
  std::vector<HeadState> at = start.heads;
  std::vector<PlanShot> p;
  for (const auto& [i, o] : seq) {
    p.push_back({i, o.head, o.pan, o.tilt, o.brightness, move(rig, at, o)});
    at[o.head].pan_deg = o.pan, at[o.head].tilt_deg = o.tilt;
  }
  return p;
}

double total_move(const std::vector<PlanShot>& p) {
  double s = 0;
  for (const auto& x : p) s += x.move_s;
  return s;
}

}  // namespace

std::vector<PlanShot> plan_as_given(const RigCalibration& c, const Rig& rig, const std::vector<Vec3>& dirs,
                                    const RigState& start) {
  std::vector<std::pair<int, Option>> seq;
  for (size_t i = 0; i < dirs.size(); ++i) {
    const auto opts = options(c, rig, dirs[i], i);
    seq.push_back({static_cast<int>(i),
                   *std::max_element(opts.begin(), opts.end(),
                                     [](const Option& a, const Option& b) { return a.brightness < b.brightness; })});
  }
  return replay(rig, seq, start);
}

std::vector<PlanShot> plan_ordered(const RigCalibration& c, const Rig& rig, const std::vector<Vec3>& dirs,
                                   const RigState& start) {
  std::vector<std::vector<Option>> opts;
  for (size_t i = 0; i < dirs.size(); ++i) opts.push_back(options(c, rig, dirs[i], i));
  // greedy: from where the heads are, the cheapest next (direction, head)
  std::vector<HeadState> at = start.heads;
  std::vector<bool> done(dirs.size(), false);
  std::vector<std::pair<int, Option>> seq;
  for (size_t n = 0; n < dirs.size(); ++n) {
    double best = std::numeric_limits<double>::infinity();
    std::pair<int, Option> pick{-1, {}};
    for (size_t i = 0; i < dirs.size(); ++i)
      if (!done[i])
        for (const auto& o : opts[i]) {
          const double m = move(rig, at, o);
          if (m < best) best = m, pick = {static_cast<int>(i), o};
        }
    done[pick.first] = true;
    at[pick.second.head].pan_deg = pick.second.pan, at[pick.second.head].tilt_deg = pick.second.tilt;
    seq.push_back(pick);
  }
  // 2-opt: reverse a stretch when the whole sequence's moves get shorter (the heads' positions carried along)
  std::vector<PlanShot> cur = replay(rig, seq, start);
  double cost = total_move(cur);
  for (bool better = true; better;) {
    better = false;
    for (size_t a = 0; a + 1 < seq.size(); ++a)
      for (size_t b = a + 1; b < std::min(seq.size(), a + 48); ++b) {  // stretches of up to 48 shots
        std::reverse(seq.begin() + a, seq.begin() + b + 1);
        const std::vector<PlanShot> p = replay(rig, seq, start);
        const double c2 = total_move(p);
        if (c2 < cost - 1e-9)
          cost = c2, cur = p, better = true;
        else
          std::reverse(seq.begin() + a, seq.begin() + b + 1);
      }
  }
  return cur;
}

PlanCost plan_cost(const std::vector<PlanShot>& p, const CaptureTimes& t) {
  PlanCost c;
  for (const auto& s : p) c.move_s += s.move_s, c.exposure_s += t.exposure_s, c.download_s += t.download_s;
  return c;
}

namespace {
json cost_json(const PlanCost& c) {
  return {{"move_s", c.move_s}, {"exposure_s", c.exposure_s}, {"download_s", c.download_s}, {"total_s", c.total()}};
}
void add(PlanCost& a, const PlanCost& b) {
  a.move_s += b.move_s, a.exposure_s += b.exposure_s, a.download_s += b.download_s;
}
}  // namespace

json plan_document(const DirectionSet& set, const std::string& set_path, const RigCalibration& cal, const Rig& rig,
                   RigState state, const PlanScope& scope, const CaptureTimes& times) {
  // groups of directions captured together, in the order they are captured
  std::map<int, std::vector<size_t>> groups;
  for (size_t i = 0; i < set.ids.size(); ++i) {
    const int it = scope.by_iteration ? set.inserted[i] : 0;
    if ((scope.only_iteration < 0 || set.inserted[i] == scope.only_iteration) &&
        (scope.missing.empty() || !file_exists(image_path(scope.missing, set.ids[i]))))
      groups[it].push_back(i);
  }
  if (groups.empty() && !scope.missing.empty()) groups[0];  // every image there: nothing to plan
  if (groups.empty())
    throw Error(set_path, "directions", "has none of iteration " + std::to_string(scope.only_iteration));
  RigState given_state = state;
  PlanCost given, ordered;
  json shots = json::array();
  for (const auto& [group, idx] : groups) {
    std::vector<Vec3> dirs;
    for (size_t i : idx) dirs.push_back(set.dirs[i]);
    const auto g = with_file(set_path, [&] { return plan_as_given(cal, rig, dirs, given_state); });
    const auto o = with_file(set_path, [&] { return plan_ordered(cal, rig, dirs, state); });
    add(given, plan_cost(g, times)), add(ordered, plan_cost(o, times));
    for (const auto& s : g)
      given_state.heads[s.head].pan_deg = s.pan_deg, given_state.heads[s.head].tilt_deg = s.tilt_deg;
    for (const auto& s : o) {
      state.heads[s.head].pan_deg = s.pan_deg, state.heads[s.head].tilt_deg = s.tilt_deg;
      shots.push_back({{"id", set.ids[idx[s.index]]},
                       {"iteration", set.inserted[idx[s.index]]},
                       {"head", rig.heads[s.head].name},
                       {"pan_deg", s.pan_deg},
                       {"tilt_deg", s.tilt_deg},
                       {"move_s", s.move_s}});
    }
  }
  json doc{{"schema", "rf/plan/1"},
           {"set", set_path},
           {"groups", groups.size()},
           {"shots", shots},
           {"as_given", cost_json(given)},
           {"ordered", cost_json(ordered)},
           {"per_bracket", {{"exposure_s", times.exposure_s}, {"download_s", times.download_s}}}};
  return doc;
}

}  // namespace rf
