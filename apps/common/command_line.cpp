#include "command_line.h"

#include <pcl_isomatch/detail/text_values.h>

#include <pcl/console/parse.h>

#include <algorithm>
#include <cctype>
#include <limits>

namespace pcl
{
namespace isomatch
{
namespace
{
// The text after \a option, or nullptr (with \a error set) when the option ends the line.
const char *
optionText (int argc, char **argv, const char *option, std::string &error, bool &present)
{
  const int index = pcl::console::find_argument (argc, argv, option);
  present = index >= 0;
  if (!present)
    return nullptr;
  if (index + 1 >= argc)
  {
    error = std::string ("option ") + option + " needs a value; see -h";
    return nullptr;
  }
  return argv[index + 1];
}

bool
malformed (const char *option, const char *text, const char *expected, std::string &error)
{
  error = std::string ("option ") + option + " got '" + text + "' but needs " + expected + "; see -h";
  return false;
}

template <typename Integer>
bool
parseInteger (int argc, char **argv, const char *option, Integer &value, std::string &error)
{
  bool present = false;
  const char *text = optionText (argc, argv, option, error, present);
  if (!present)
    return true;
  if (text == nullptr)
    return false;
  if (!detail::parseWholeInteger (text, value))
    return malformed (option, text, std::numeric_limits<Integer>::is_signed ? "an integer" : "a non-negative integer",
                      error);
  return true;
}
} // namespace

bool
parseOption (int argc, char **argv, const char *option, int &value, std::string &error)
{
  return parseInteger (argc, argv, option, value, error);
}

bool
parseOption (int argc, char **argv, const char *option, unsigned &value, std::string &error)
{
  return parseInteger (argc, argv, option, value, error);
}

bool
parseOption (int argc, char **argv, const char *option, std::size_t &value, std::string &error)
{
  return parseInteger (argc, argv, option, value, error);
}

bool
parseOption (int argc, char **argv, const char *option, double &value, std::string &error)
{
  bool present = false;
  const char *text = optionText (argc, argv, option, error, present);
  if (!present)
    return true;
  if (text == nullptr)
    return false;
  if (!detail::parseFiniteNumber (text, value))
    return malformed (option, text, "a finite number", error);
  return true;
}

bool
parseOption (int argc, char **argv, const char *option, std::string &value, std::string &error)
{
  bool present = false;
  const char *text = optionText (argc, argv, option, error, present);
  if (present && text != nullptr)
    value = text;
  return !present || text != nullptr;
}
bool
positionalArguments (int argc, char **argv, const std::vector<std::string> &valued_options,
                     std::vector<std::string> &files, std::string &error, const std::vector<std::string> &switches)
{
  files.clear ();
  for (int i = 1; i < argc; ++i)
  {
    const std::string word = argv[i];
    const bool is_option = word.size () > 1 && word[0] == '-' && !std::isdigit (static_cast<unsigned char> (word[1]));
    if (!is_option)
      files.push_back (word);
    else if (std::find (valued_options.begin (), valued_options.end (), word) != valued_options.end ())
      ++i;
    else if (word != "-h" && std::find (switches.begin (), switches.end (), word) == switches.end ())
    {
      error = "unknown option '" + word + "'; see -h";
      return false;
    }
  }
  return true;
}
} // namespace isomatch
} // namespace pcl
