// A test catalogue: `count` events spread uniformly in a cube of side
// 2 * half_side at mine coordinates (500 km east, 6,000 km north), one a
// minute, with the magnitude that `magnitude(i, random)` gives event i;
// added to the document as dataset "events" (from events.csv).
#pragma once

#include "core/document/document.h"

#include <random>

namespace adit::test {

inline const Vec3 kMineOffset{500000.0, 6000000.0, -800.0};

template <class Magnitude>
void add_event_blob(core::Document& document, int count, double half_side, unsigned seed,
                    Magnitude magnitude) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-half_side, half_side);
  PointSet events;
  Field time{"time", FieldKind::Scalar, "s", {}}, size{"magnitude", FieldKind::Scalar, "", {}};
  for (int i = 0; i < count; ++i) {
    events.positions.push_back(kMineOffset + Vec3{unit(random), unit(random), unit(random)});
    time.values.push_back(1.77e9 + 60.0 * i);
    size.values.push_back(magnitude(i, random));
  }
  events.attributes.set(time);
  events.attributes.set(size);
  core::DatasetData data;
  data.source_file = "events.csv";
  data.point_sets.push_back(events);
  document.add("events", std::move(data));
}

}  // namespace adit::test
