#pragma once
// The apps' reading of SignatureOptions from the command line, their -h text and log lines.
#include <pcl_isomatch/signature_options.h>

#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief Print the lines of -h that describe SignatureOptions, with their defaults. */
void
printSignatureOptionsHelp ();

/** \brief Print the line of -h that describes -method, for the apps that take it. */
void
printSignatureMethodHelp ();

/** \brief Whether an app takes -method: the retrieval app names its methods with -methods. */
enum class MethodOption
{
  ABSENT,
  ACCEPTED
};

/** \brief Read SignatureOptions from the command line.
  * \param[in] argc, argv the program's arguments
  * \param[out] options the parsed options (defaults where an option is absent)
  * \param[out] error one line naming the bad option and its allowed values
  * \param[in] method_option ACCEPTED reads -method, and then refuses the GDM signature's own
  * options with a spectral method
  * \return false when a value is out of range or malformed
  */
bool
parseSignatureOptions (int argc, char **argv, SignatureOptions &options, std::string &error,
                       MethodOption method_option = MethodOption::ABSENT);

/** \brief The names of the options parseSignatureOptions reads, all of which take a value; an
  * app that takes -method adds it. */
std::vector<std::string>
signatureOptionNames ();

/** \brief One line describing the surface and GDM options, for logs and cached results. */
std::string
describeSignatureOptions (const SignatureOptions &options);

/** \brief One line naming options.method and every setting of that method's signature, for the
  * logs of the apps that take -method. */
std::string
describeSignatureMethod (const SignatureOptions &options);
} // namespace isomatch
} // namespace pcl
