#pragma once
// The retrieval methods built on the Laplace–Beltrami spectrum; internal to the library.

#include <pcl_isomatch/retrieval/retrieval_methods.h>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace detail
{
/** \brief The spectral methods' names, in the order retrievalMethodNames () lists them. */
std::vector<std::string>
spectralRetrievalMethodNames ();

/** \brief Make a spectral method by name; nullptr for a name that is not one of them. */
RetrievalMethod::Ptr
makeSpectralRetrievalMethod (const std::string &name, const SignatureOptions &options);
} // namespace detail
} // namespace isomatch
} // namespace pcl
