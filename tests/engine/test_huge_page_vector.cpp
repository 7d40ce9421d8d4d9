// The allocator of the large particle and pair arrays: buffers of a huge page or more start on a
// huge page and are marked for huge pages before their first touch; smaller ones, and the contents
// across a growth from one kind to the other, behave as a std::vector's.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/huge_page_vector.hpp"

using thicken::HugePageVector;
using thicken::kHugePage;

namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// The kernel's transparent huge page mode: the bracketed word of .../enabled ("" if unreadable).
std::string thp_mode() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(f, line);
  const auto a = line.find('['), b = line.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : line.substr(a + 1, b - a - 1);
}

// The THPeligible field of the mapping of /proc/self/smaps that holds p (-1 if not found).
int thp_eligible(const void* p) {
  std::ifstream f("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(f, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') inside = lo <= address(p) && address(p) < hi;
    if (inside && line.rfind("THPeligible:", 0) == 0) return std::stoi(line.substr(12));
  }
  return -1;
}

}  // namespace

TEST(HugePageVector, ALargeBufferStartsOnAHugePage) {
  HugePageVector<double> v(3 * kHugePage / sizeof(double) + 5, 1.5);
  EXPECT_EQ(address(v.data()) % kHugePage, 0u);
  EXPECT_EQ(v.back(), 1.5);
}

TEST(HugePageVector, ContentsSurviveGrowthFromSmallToLargeBuffers) {
  HugePageVector<std::int32_t> v;
  const std::int32_t n = static_cast<std::int32_t>(2 * kHugePage / sizeof(std::int32_t));
  for (std::int32_t k = 0; k < n; ++k) v.push_back(3 * k + 1);  // through both kinds of buffer
  EXPECT_EQ(address(v.data()) % kHugePage, 0u);
  std::int64_t wrong = 0;
  for (std::int32_t k = 0; k < n; ++k) wrong += v[k] != 3 * k + 1;
  EXPECT_EQ(wrong, 0);
  v.resize(10);
  v.shrink_to_fit();  // back to a small buffer
  EXPECT_EQ(v[9], 28);
}

TEST(HugePageVector, ALargeBufferIsEligibleForHugePagesWhereTheKernelOffersThem) {
  const std::string mode = thp_mode();
  if (mode != "madvise" && mode != "always") GTEST_SKIP() << "transparent huge pages: '" << mode << "'";
  HugePageVector<double> v(4 * kHugePage / sizeof(double), 0.0);
  EXPECT_EQ(thp_eligible(v.data()), 1) << "mode " << mode;
  std::vector<double> plain(4 * kHugePage / sizeof(double), 0.0);
  if (mode == "madvise") {  // a plain vector is not: the check can fail
    EXPECT_EQ(thp_eligible(plain.data()), 0);
  }
}
