// [[probes.force]]: the pressure force on a tank face, or on an STL wall (each or the part of it
// inside a box), summed over the first wall layer's particles; each writes <name>.csv.
#include "mpsk/config/model_entry.hpp"

#include "sensor_keys.hpp"

#include <sstream>

namespace mpsk {

namespace {

bool partOfFace(const Deck& d, const SensorSettings& s) {
  const TankShape& t = d.tanks[s.tank];
  for (int k = 0; k < d.dim; ++k)
    if (k != s.axis && (s.region[0][k] > t.min[k] || s.region[1][k] < t.max[k]))
      return true;
  return false;
}

} // namespace

ModelEntry forceProbeEntry() {
  using Kind = SensorSettings::Kind;
  ModelEntry e{
      "force",
      [](DeckSection& s, Deck& d) {
        sensors::readEach(s, d, Kind::Force, "force", [&](DeckSection& t, SensorSettings& p) {
          // an STL wall's index, or the tank's and the face: checked with the geometry
          if (t.has("wall")) {
            p.wall = t.integer("wall", 0, 0, 1 << 20, "the index of the [[geometry.wall]]");
            for (const char* k : {"tank", "face"})
              if (t.has(k))
                t.fail(k, "no tank face with `wall`: a force probe sums an STL wall's layer or a "
                          "tank face's");
          } else {
            p.tank = t.integer("tank", 0, 0, 1 << 20, "the index of the [[geometry.tank]]");
            const std::vector<std::string> faces =
                d.dim == 2 ? std::vector<std::string>{"x-", "x+", "y-", "y+"}
                           : std::vector<std::string>{"x-", "x+", "y-", "y+", "z-", "z+"};
            const std::string face = t.choice("face", "", faces);
            if (face.empty())
              t.missing("face", "the tank face (\"x+\" is the wall at the tank's largest x), or "
                                "`wall`, the index of an STL [[geometry.wall]]");
            p.axis = face[0] - 'x';
            Vec3 n{0.0, 0.0, 0.0};
            n[p.axis] = face[1] == '+' ? -1.0 : 1.0; // into the fluid
            p.normal = n;
          }
          const auto lo = t.vector("min", d.dim,
                                   "a corner of the box that bounds the summed part "
                                   "of the face or wall, m");
          const auto hi = t.vector("max", d.dim, "the box's opposite corner, m");
          if (lo.has_value() != hi.has_value())
            t.fail(lo ? "min" : "max", "both min and max, or neither (the whole face)");
          p.region = {lo.value_or(Vec3{-1e300, -1e300, -1e300}),
                      hi.value_or(Vec3{1e300, 1e300, 1e300})};
          for (int k = 0; k < d.dim; ++k)
            if (lo && !((*lo)[k] < (*hi)[k]))
              t.fail("max", "every coordinate above min's");
        });
      },
      sensors::any<Kind::Force>,
      [](const Deck& d) {
        std::ostringstream m;
        for (const SensorSettings& s : d.sensors)
          if (s.kind == Kind::Force && s.wall >= 0)
            m << (m.tellp() > 0 ? " " : "") << "force(" << s.name << " on "
              << d.wall_meshes[s.wall].name << " (" << d.wall_meshes[s.wall].mesh.path << ")"
              << (s.region[0][0] > -1e299 ? " inside a box" : "") << ", vector, "
              << sensors::cadence(s) << ")";
          else if (s.kind == Kind::Force)
            m << (m.tellp() > 0 ? " " : "") << "force(" << s.name << " on the face of "
              << d.tanks[s.tank].name << " facing " << vectorText(*s.normal, d.dim)
              << (partOfFace(d, s) ? " inside a box" : "") << ", " << sensors::cadence(s) << ")";
        return m.str();
      }};
  e.checkScene = [](Deck& d) {
    for (SensorSettings& s : d.sensors) {
      if (s.kind != Kind::Force)
        continue;
      if (s.wall >= 0) {
        if (s.wall >= int(d.wall_meshes.size()))
          throw DeckError(d.source + ": " + s.key + ".wall = " + std::to_string(s.wall) +
                          ": expected the index of a [[geometry.wall]] (the deck has " +
                          std::to_string(d.wall_meshes.size()) + ")");
        continue;
      }
      const int tank = s.tank;
      if (tank >= int(d.tanks.size()))
        throw DeckError(d.source + ": " + s.key + ".tank = " + std::to_string(tank) +
                        ": expected the index of a [[geometry.tank]] (the deck has " +
                        std::to_string(d.tanks.size()) + ")");
      const TankShape& t = d.tanks[tank];
      const int up = d.dim - 1;
      if (s.axis == up && (*s.normal)[up] < 0 && t.open_top)
        throw DeckError(d.source + ": " + s.key + ".face: " + t.name +
                        " is open at the top: expected a face with a wall");
      s.face = (*s.normal)[s.axis] > 0 ? t.min[s.axis] : t.max[s.axis];
      for (int k = 0; k < d.dim; ++k)
        if (k != s.axis) {
          s.region[0][k] = std::max(s.region[0][k], t.min[k]);
          s.region[1][k] = std::min(s.region[1][k], t.max[k]);
          if (!(s.region[0][k] < s.region[1][k]))
            throw DeckError(d.source + ": " + s.key + ": the box min..max misses the face of " +
                            t.name + ": expected a box that overlaps it");
        }
    }
  };
  return e;
}

} // namespace mpsk
