#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Strict versions of pcl::console::parse_argument for the apps.
  *
  * pcl::console::parse_argument ignores a malformed value ("-n abc" keeps the default) and
  * accepts a missing one; these return false with a one-line \a error instead, so a typo never
  * silently runs with a default. An absent option leaves \a value untouched and returns true.
  * \param[in] argc, argv the program's arguments
  * \param[in] option the option's name with its dash, e.g. "-n"
  * \param[in,out] value the default on entry, the parsed value on return
  * \param[out] error set when false is returned
  */
bool
parseOption (int argc, char **argv, const char *option, int &value, std::string &error);
/** \copydoc parseOption(int, char **, const char *, int &, std::string &) */
bool
parseOption (int argc, char **argv, const char *option, unsigned &value, std::string &error);
/** \copydoc parseOption(int, char **, const char *, int &, std::string &) */
bool
parseOption (int argc, char **argv, const char *option, std::size_t &value, std::string &error);
/** \copydoc parseOption(int, char **, const char *, int &, std::string &) */
bool
parseOption (int argc, char **argv, const char *option, double &value, std::string &error);
/** \copydoc parseOption(int, char **, const char *, int &, std::string &) */
bool
parseOption (int argc, char **argv, const char *option, std::string &value, std::string &error);

/** \brief The file arguments of a command line, refusing options the app does not know.
  * \param[in] argc, argv the program's arguments
  * \param[in] valued_options the options that take a value ("-n"), whose value is skipped
  * \param[out] files the remaining arguments, in order
  * \param[out] error one line naming the unknown option, set when false is returned
  * \param[in] switches the options that take no value ("-xyz"); a lone "-h" is always one
  */
bool
positionalArguments (int argc, char **argv, const std::vector<std::string> &valued_options,
                     std::vector<std::string> &files, std::string &error,
                     const std::vector<std::string> &switches = {});

} // namespace isomatch
} // namespace pcl
