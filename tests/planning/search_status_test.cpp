#include "slalom/planning/search_trace.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string_view>

namespace slalom::planning {
namespace {

TEST(SearchStatus, EveryStatusHasItsOwnName) {
  std::set<std::string_view> names;
  for (const SearchStatus s : {SearchStatus::running, SearchStatus::found, SearchStatus::unreachable,
                               SearchStatus::stopped, SearchStatus::invalid_start}) {
    EXPECT_NE(to_string(s), "?") << static_cast<int>(s);
    names.insert(to_string(s));
  }
  EXPECT_EQ(names.size(), 5u);
  // The enumerators count up from 0: the value after the last is no status, so the list above is all.
  EXPECT_EQ(to_string(static_cast<SearchStatus>(5)), "?");
}

}  // namespace
}  // namespace slalom::planning
