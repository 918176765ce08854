// Malformed catalogues: every refusal names the file, and the line and
// column where there is one; nothing is half-loaded silently.
#include "catalogue_test_util.h"

using namespace adit;
using namespace adit::catalogue;
using namespace adit::catalogue::test;

namespace {

std::string error_of(const std::string& name, const std::string& text,
                     const CatalogueOptions& options = {}) {
  try {
    read_text(name, text, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a bad number is refused with its file, line and column") {
  const std::string message =
      error_of("bad-number.csv", "x,y,z,magnitude\n1,2,3,0.5\n\n4,5,6,1.2.3\n");
  CHECK_THAT(message,
             Catch::Contains("bad-number.csv:4: column 'magnitude': '1.2.3' is not a number"));
  CHECK_THAT(error_of("bad-coordinate.csv", "x,y,z\n1,2,3\n1,north,3\n"),
             Catch::Contains("bad-coordinate.csv:3: column 'y': 'north' is not a number"));
  CHECK_THAT(error_of("bad-attribute.csv", "x,y,z,snr\n1,2,3,4\n1,2,3,high\n"),
             Catch::Contains("bad-attribute.csv:3: column 'snr': 'high' is not a number"));
}

TEST_CASE("a row with another number of cells is refused with its line") {
  CHECK_THAT(error_of("short-row.csv", "x,y,z\n1,2,3\n1,2\n"),
             Catch::Contains("short-row.csv:3: 2 cells, the header has 3 (comma delimited)"));
}

TEST_CASE("an impossible origin time is refused with its line") {
  CHECK_THAT(error_of("month.csv", "x,y,z,year,month,day\n1,2,3,2020,13,1\n"),
             Catch::Contains("month.csv:2: origin time: month must be 1 to 12"));
  CHECK_THAT(error_of("iso.csv", "x,y,z,time\n1,2,3,yesterday\n"),
             Catch::Contains("iso.csv:2: column 'time'"));
  CHECK_THAT(error_of("leap.csv", "x,y,z,year,month,day\n1,2,3,2019,2,29\n"),
             Catch::Contains("leap.csv:2: origin time: day is not in that month"));
}

TEST_CASE("a file with no usable rows is refused") {
  CHECK_THAT(error_of("header-only.csv", "x,y,z\n"),
             Catch::Contains("header-only.csv: no usable rows after the header"));
  CHECK_THAT(error_of("all-nan.csv", "x,y,z\nNaN,1,2\n3,NaN,4\n"),
             Catch::Contains("all-nan.csv: no usable rows; skipped rows: 2 (2 without usable "
                             "coordinates: lines 2, 3)"));
  CHECK_THAT(error_of("empty.csv", ""), Catch::Contains("empty.csv: empty file"));
  CHECK_THAT(error_of("comments.csv", "# nothing\n\n"),
             Catch::Contains("comments.csv: no header line"));
}

TEST_CASE("a missing mapped column is named, with the header's columns") {
  CatalogueOptions options;
  options.columns.names[static_cast<std::size_t>(Role::Magnitude)] = "Mw";
  CHECK_THAT(
      error_of("no-mw.csv", "x,y,z,ML\n1,2,3,0.1\n", options),
      Catch::Contains(
          "no-mw.csv:1: no column 'Mw' for magnitude (parameter magnitude_column or the preset); "
          "the header has 'x', 'y', 'z', 'ML'"));
  CHECK_THAT(error_of("no-z.csv", "easting,northing,magnitude\n1,2,3\n"),
             Catch::Contains("no-z.csv:1: no z coordinate column"));
  options = {};
  options.preset = "toc2me";
  CHECK_THAT(error_of("not-toc2me.csv", "x,y,z\n1,2,3\n", options),
             Catch::Contains("no column 'Year' for year"));
  CHECK_THAT(error_of("half-split.csv", "x,y,z,year,day\n1,2,3,2020,1\n"),
             Catch::Contains(
                 "half-split.csv:1: the origin time is split across columns but no month column"));
}

TEST_CASE("binary input is refused as not text") {
  CHECK_THAT(error_of("binary.csv", std::string("x,y,z\n1,2\0,3\n", 12)),
             Catch::Contains("binary.csv: not a text file"));
}
