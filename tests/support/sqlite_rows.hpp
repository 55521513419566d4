// The rows of an SQL query on a database file, as text, for comparing with EXPECT_EQ.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mrpb/sqlite_db.hpp"

namespace mrpb::testing {

// One string per row: the columns joined by "|", NULL as "NULL". Opens `db` read-only, waiting
// out the write locks of a suite that is running; a file that does not open or a query that
// fails is a test failure and gives the rows read so far.
inline std::vector<std::string> queryRows(const std::filesystem::path& db, const std::string& sql) {
  std::vector<std::string> out;
  try {
    SqliteDb h(db, SqliteDb::Mode::kReadOnly);
    SqliteStatement s = h.prepare(sql);
    while (s.step()) {
      std::string line;
      for (int i = 0; i < s.columnCount(); ++i)
        line += (i > 0 ? "|" : "") + (s.isNull(i) ? std::string("NULL") : s.text(i));
      out.push_back(line);
    }
  } catch (const SqliteError& e) {
    ADD_FAILURE() << e.what();
  }
  return out;
}

}  // namespace mrpb::testing
