#include <pcl_isomatch/detail/text_values.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace pcl
{
namespace isomatch
{
namespace detail
{
namespace
{
template <typename Integer>
bool
parseInteger (const char *text, Integer &value)
{
  errno = 0;
  char *end = nullptr;
  const long long parsed = std::strtoll (text, &end, 10);
  const bool in_range = parsed >= static_cast<long long> (std::numeric_limits<Integer>::min ()) &&
                        static_cast<unsigned long long> (parsed) <=
                            static_cast<unsigned long long> (std::numeric_limits<Integer>::max ());
  if (end == text || *end != '\0' || errno == ERANGE || !in_range)
    return false;
  value = static_cast<Integer> (parsed);
  return true;
}
} // namespace

bool
parseWholeInteger (const char *text, int &value)
{
  return parseInteger (text, value);
}

bool
parseWholeInteger (const char *text, unsigned &value)
{
  return parseInteger (text, value);
}

bool
parseWholeInteger (const char *text, std::size_t &value)
{
  return parseInteger (text, value);
}

bool
parseFiniteNumber (const char *text, double &value)
{
  char *end = nullptr;
  const double parsed = std::strtod (text, &end);
  if (end == text || *end != '\0' || !std::isfinite (parsed))
    return false;
  value = parsed;
  return true;
}
} // namespace detail
} // namespace isomatch
} // namespace pcl
