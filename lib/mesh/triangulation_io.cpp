#include "mesh/triangulation_io.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/error.hpp"

namespace rf {
namespace {
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
Vec3 to_vec(const json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }
}  // namespace

json tri_to_json(const Triangulation& t, const std::string& set_path) {
  json verts = json::array(), tris = json::array(), rings = json::array(), boundary = json::array();
  for (size_t i = 0; i < t.dirs.size(); ++i) verts.push_back({{"id", t.ids[i]}, {"dir", vec(t.dirs[i])}});
  double min_edge = M_PI, max_cr = 0;
  for (size_t i = 0; i < t.tris.size(); ++i) {
    const auto& v = t.tris[i];
    tris.push_back({{"ids", {t.ids[v[0]], t.ids[v[1]], t.ids[v[2]]}},
                    {"circumcentre", vec(t.circumcentre[i])},
                    {"circumradius_rad", t.circumradius_rad[i]}});
    for (int e = 0; e < 3; ++e) min_edge = std::min(min_edge, angle_between(t.dirs[v[e]], t.dirs[v[(e + 1) % 3]]));
    max_cr = std::max(max_cr, t.circumradius_rad[i]);
  }
  for (size_t i = 0; i < t.one_rings.size(); ++i) {
    json nb = json::array();
    for (int k : t.one_rings[i]) nb.push_back(t.ids[k]);
    rings.push_back({{"id", t.ids[i]}, {"neighbours", std::move(nb)}});
  }
  for (int b : t.boundary) boundary.push_back(t.ids[b]);
  // the arrays moved in, not copied (an initializer list copies every value)
  json doc{{"schema", schema_id("tri")},
           {"set", set_path},
           {"stats",
            {{"directions", t.dirs.size()},
             {"triangles", t.tris.size()},
             {"boundary", t.boundary.size()},
             {"covered_sr", covered_solid_angle(t)},
             {"min_edge_rad", min_edge},
             {"max_circumradius_rad", max_cr}}}};
  doc["vertices"] = std::move(verts), doc["triangles"] = std::move(tris), doc["boundary"] = std::move(boundary);
  doc["one_rings"] = std::move(rings);
  return doc;
}

Triangulation read_tri(const std::string& path) {
  const json doc = read_manifest(path, "tri");
  return with_file(path, [&] {
    Triangulation t;
    std::unordered_map<int, int> index;
    const json& vs = doc["vertices"];
    for (size_t i = 0; i < vs.size(); ++i) {
      const int id = vs[i]["id"].get<int>();
      if (!index.emplace(id, static_cast<int>(i)).second)
        throw Error("", "vertices[" + std::to_string(i) + "].id", "id " + std::to_string(id) + " appears twice");
      t.ids.push_back(id);
      Vec3 d = to_vec(vs[i]["dir"]);
      if (!d.allFinite() || std::abs(d.norm() - 1) > 1e-9)
        throw Error("", "vertices[" + std::to_string(i) + "].dir", "is not a finite unit vector");
      t.dirs.push_back(d);
    }
    // the field's name (array, index, member) is built only for the error
    auto lookup = [&](const json& id, const char* array, size_t i, const char* member) {
      auto it = index.find(id.get<int>());
      if (it == index.end())
        throw Error("", std::string(array) + "[" + std::to_string(i) + "]" + member,
                    "refers to id " + std::to_string(id.get<int>()) + ", not a vertex");
      return it->second;
    };
    const json& ts = doc["triangles"];
    for (size_t i = 0; i < ts.size(); ++i) {
      std::array<int, 3> v;
      for (int k = 0; k < 3; ++k) v[k] = lookup(ts[i]["ids"][k], "triangles", i, ".ids");
      t.tris.push_back(v);
      t.circumcentre.push_back(to_vec(ts[i]["circumcentre"]));
      t.circumradius_rad.push_back(ts[i]["circumradius_rad"].get<double>());
    }
    for (size_t i = 0; i < doc["boundary"].size(); ++i)
      t.boundary.push_back(lookup(doc["boundary"][i], "boundary", i, ""));
    t.one_rings.assign(t.ids.size(), {});
    const json& rs = doc["one_rings"];
    for (size_t i = 0; i < rs.size(); ++i) {
      const int v = lookup(rs[i]["id"], "one_rings", i, ".id");
      for (const json& nb : rs[i]["neighbours"]) t.one_rings[v].push_back(lookup(nb, "one_rings", i, ".neighbours"));
    }
    if (t.boundary.empty()) throw Error("", "boundary", "is empty: a triangulation of the hemisphere has a boundary");
    if (const std::string p = triangulation_problem(t); !p.empty())
      throw Error("", "triangles", p + " (edited by hand? run triangulate on the set again)");
    return t;
  });
}

}  // namespace rf
