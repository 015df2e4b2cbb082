#include "command_line.h"
#include "command_line_arguments.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using command_line_test::Arguments;

TEST (CommandLine, AbsentOptionKeepsTheDefault)
{
  Arguments args ({"app", "in.ply"});
  int n = 256;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-n", n, error));
  EXPECT_EQ (n, 256);
  EXPECT_TRUE (error.empty ());
}

TEST (CommandLine, ParsesEveryType)
{
  Arguments args ({"app", "-n", "64", "-seed", "7", "-samples", "1000", "-angle", "30.5", "-out", "x.pcd"});
  int n = 0;
  unsigned seed = 0;
  std::size_t samples = 0;
  double angle = 0;
  std::string out;
  std::string error;
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-n", n, error));
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-seed", seed, error));
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-samples", samples, error));
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-angle", angle, error));
  EXPECT_TRUE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-out", out, error));
  EXPECT_EQ (n, 64);
  EXPECT_EQ (seed, 7u);
  EXPECT_EQ (samples, 1000u);
  EXPECT_DOUBLE_EQ (angle, 30.5);
  EXPECT_EQ (out, "x.pcd");
}

TEST (CommandLine, MalformedValueIsAnErrorNamingTheOption)
{
  for (const char *text : {"abc", "12x", "", "1e3"})
  {
    Arguments args ({"app", "-n", text});
    int n = 256;
    std::string error;
    EXPECT_FALSE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-n", n, error)) << text;
    EXPECT_EQ (n, 256);
    EXPECT_NE (error.find ("-n"), std::string::npos) << error;
  }
}

TEST (CommandLine, NegativeOrHugeValueForUnsignedIsAnError)
{
  Arguments args ({"app", "-seed", "-3", "-samples", "99999999999999999999999"});
  unsigned seed = 1;
  std::size_t samples = 5;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-seed", seed, error));
  EXPECT_FALSE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-samples", samples, error));
  EXPECT_EQ (seed, 1u);
  EXPECT_EQ (samples, 5u);
}

TEST (CommandLine, MissingValueIsAnError)
{
  Arguments args ({"app", "in.ply", "-angle"});
  double angle = 45;
  std::string path;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-angle", angle, error));
  EXPECT_NE (error.find ("needs a value"), std::string::npos);
  Arguments args2 ({"app", "-references"});
  EXPECT_FALSE (pcl::isomatch::parseOption (args2.argc (), args2.argv (), "-references", path, error));
}

TEST (CommandLine, NonFiniteNumberIsAnError)
{
  Arguments args ({"app", "-angle", "nan"});
  double angle = 45;
  std::string error;
  EXPECT_FALSE (pcl::isomatch::parseOption (args.argc (), args.argv (), "-angle", angle, error));
  EXPECT_DOUBLE_EQ (angle, 45);
}
