// The ToC2ME catalogue (Eaton et al. 2018; 4,083 events, UTM coordinates,
// TVD positive down, split origin times, NaN cells) read from /work/shared
// (its licence is not stated, so it is not in the repository). The expected
// values come from the text itself, parsed here with plain strtod and glibc's
// timegm, not with the importer's code.
#include "catalogue_test_util.h"

#include <adit/viz/file_bytes.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace adit;
using namespace adit::catalogue;
using namespace adit::catalogue::test;

namespace {

const char* const kCatalogue =
    "/work/shared/data/seismic/ToC2ME-Eaton2018/Catalog_Eaton2018_SRL.csv";

struct Row {
  std::vector<std::string> cells;
  double number(std::size_t i) const { return std::strtod(cells.at(i).c_str(), nullptr); }
};

std::vector<Row> plain_rows() {
  std::ifstream in(kCatalogue);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.cells.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

bool catalogue_present() {
  if (std::ifstream(kCatalogue)) return true;
  WARN("skipped: " << kCatalogue
                   << " is absent (the ToC2ME catalogue is read from /work/shared, not shipped)");
  return false;
}

ImportedData read_real() {
  SilentProgress progress;
  return read_catalogue(kCatalogue, viz::read_file_bytes(kCatalogue), {}, progress);
}

}  // namespace

TEST_CASE("the ToC2ME catalogue imports every event with its time span and magnitudes") {
  if (!catalogue_present()) return;
  const std::vector<Row> rows = plain_rows();
  REQUIRE(rows.size() == 4083);
  const ImportedData data = read_real();
  REQUIRE(data.point_sets.size() == 1);
  const PointSet& set = data.point_sets[0];
  CHECK(set.positions.size() == 4083);
  CHECK(warning_starting(data, "skipped rows: ").empty());

  double first = INFINITY, last = -INFINITY, m_min = INFINITY, m_max = -INFINITY;
  for (const Row& r : rows) {
    const double t = utc_seconds(static_cast<int>(r.number(1)), static_cast<int>(r.number(2)),
                                 static_cast<int>(r.number(3)), static_cast<int>(r.number(4)),
                                 static_cast<int>(r.number(5)), r.number(6));
    first = std::min(first, t);
    last = std::max(last, t);
    m_min = std::min(m_min, r.number(10));
    m_max = std::max(m_max, r.number(10));
  }
  const Field& time = attribute(data, "time");
  CHECK(*std::min_element(time.values.begin(), time.values.end()) == Approx(first).margin(1e-6));
  CHECK(*std::max_element(time.values.begin(), time.values.end()) == Approx(last).margin(1e-6));
  CHECK(last - first > 10 * 86400.0);  // the catalogue spans weeks of hydraulic fracturing
  const Field& magnitude = attribute(data, "magnitude");
  CHECK(*std::min_element(magnitude.values.begin(), magnitude.values.end()) == m_min);
  CHECK(*std::max_element(magnitude.values.begin(), magnitude.values.end()) == m_max);
  for (const char* kept : {"EventID", "MWBB", "MWg", "MLBB", "MLg"})
    CHECK(set.attributes.find(kept));

  // NaN cells counted per column, as the text has them.
  std::size_t nan_mwbb = 0;
  for (const Row& r : rows) nan_mwbb += r.cells.at(11).find("NaN") != std::string::npos;
  CHECK(nan_mwbb > 0);
  CHECK_THAT(warning_starting(data, "NaN cells: "),
             Catch::Contains("'MWBB' " + std::to_string(nan_mwbb)));
}

TEST_CASE("the ToC2ME events at 6e6 m northing are placed to the millimetre") {
  if (!catalogue_present()) return;
  const std::vector<Row> rows = plain_rows();
  const ImportedData data = read_real();
  const PointSet& set = data.point_sets.at(0);
  REQUIRE(set.positions.size() == rows.size());
  double worst = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Vec3 p = set.positions[i];
    worst = std::max({worst, std::abs(p.x - rows[i].number(7)), std::abs(p.y - rows[i].number(8)),
                      std::abs(p.z + rows[i].number(9))});  // TVD is positive down
  }
  CHECK(worst < 1e-3);
  CHECK(set.positions[0].y > 6e6);
  CHECK(set.positions[0].y == 6023072.0);  // line 2 of the file: 484535,6023072,3613
  CHECK(set.positions[0].z == -3613.0);
}
