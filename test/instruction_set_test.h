#pragma once

// Kernel tests run once per instruction set the kernels are compiled for; a set this processor
// does not run is reported skipped, so a CI log shows which kernels were never exercised.

#include "../src/vector_blocks.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>

namespace pcl
{
namespace isomatch
{
namespace detail
{
inline std::string
instructionSetName (InstructionSet set)
{
  switch (set)
  {
  case InstructionSet::kAvx2: return "AVX2";
  case InstructionSet::kAvx512: return "AVX512";
  case InstructionSet::kBaseline: break;
  }
  return "Baseline";
}

// How GoogleTest prints the parameter, in test names and failures.
inline void
PrintTo (InstructionSet set, std::ostream *out)
{
  *out << instructionSetName (set);
}
} // namespace detail
} // namespace isomatch
} // namespace pcl

class EveryInstructionSet : public ::testing::TestWithParam<pcl::isomatch::detail::InstructionSet>
{
protected:
  void
  SetUp () override
  {
    if (!pcl::isomatch::detail::processorRuns (GetParam ()))
      GTEST_SKIP () << "this processor does not run " << pcl::isomatch::detail::instructionSetName (GetParam ())
                    << ": its kernels are not tested here";
  }

public:
  static std::string
  parameterName (const ::testing::TestParamInfo<pcl::isomatch::detail::InstructionSet> &info)
  {
    return pcl::isomatch::detail::instructionSetName (info.param);
  }
};

#define PCL_ISOMATCH_ON_EVERY_INSTRUCTION_SET(fixture)                                                                 \
  INSTANTIATE_TEST_SUITE_P (, fixture, ::testing::ValuesIn (pcl::isomatch::detail::compiledInstructionSets ()),        \
                            EveryInstructionSet::parameterName)
