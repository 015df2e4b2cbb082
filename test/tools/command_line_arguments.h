#pragma once

#include <string>
#include <utility>
#include <vector>

namespace command_line_test
{
/** \brief argv as the apps receive it, the program's name first, backed by strings that outlive
  * the call. */
struct Arguments
{
  explicit Arguments (std::vector<std::string> words) : storage (std::move (words))
  {
    for (auto &word : storage)
      pointers.push_back (word.data ());
  }
  int
  argc () const
  {
    return static_cast<int> (pointers.size ());
  }
  char **
  argv ()
  {
    return pointers.data ();
  }
  std::vector<std::string> storage;
  std::vector<char *> pointers;
};
} // namespace command_line_test
