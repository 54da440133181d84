// in_todays_columns (src/drum/timeseries_columns.hpp): an older timeseries.csv's rows under
// today's header, matched by column name; a row that does not fit its header is refused.
#include <gtest/gtest.h>

#include "src/drum/timeseries_columns.hpp"
#include "src/error.hpp"

namespace drumdem::drum {
namespace {

TEST(TimeseriesColumns, OlderRowsGetTodaysColumnsByName) {
  const std::string old_csv = "t_s,chi,free_flight,contacts\n0.1,0.02,5,40\n0.2,0.03,4,41\n";
  EXPECT_EQ(in_todays_columns(old_csv, "t_s,chi,free_flight,with_drum,contacts", "f"),
            "t_s,chi,free_flight,with_drum,contacts\n0.1,0.02,5,nan,40\n0.2,0.03,4,nan,41\n");
  EXPECT_EQ(in_todays_columns(old_csv, "t_s,contacts", "f"), "t_s,contacts\n0.1,40\n0.2,41\n");
  EXPECT_EQ(in_todays_columns(old_csv, "t_s,chi,free_flight,contacts", "f"), old_csv);  // today's: unchanged
  EXPECT_EQ(in_todays_columns("t_s,chi\n", "t_s,x,chi", "f"), "t_s,x,chi\n");           // a header alone
}

TEST(TimeseriesColumns, ARowThatDoesNotFitItsHeaderIsRefusedNamingTheLine) {
  try {
    in_todays_columns("t_s,chi\n0.1,0.02\n0.2\n", "t_s,with_drum,chi", "OUT/timeseries.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OUT/timeseries.csv line 3: 1 fields under a header of 2"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace drumdem::drum
