#pragma once
// Strict reading of numbers from text, shared by the settings' table and the apps' options: a
// value with trailing characters, out of its type's range or not finite is refused.
#include <cstddef>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief Read a whole decimal integer that fits \a value's type; false leaves \a value as it was. */
bool
parseWholeInteger (const char *text, int &value);
/** \copydoc parseWholeInteger(const char *, int &) */
bool
parseWholeInteger (const char *text, unsigned &value);
/** \copydoc parseWholeInteger(const char *, int &) */
bool
parseWholeInteger (const char *text, std::size_t &value);

/** \brief Read a whole finite number; false leaves \a value as it was. */
bool
parseFiniteNumber (const char *text, double &value);
} // namespace detail
} // namespace isomatch
} // namespace pcl
