#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace pcl
{
namespace isomatch
{
/** \brief The number of threads a setNumberOfThreads (n) call means, as in PCL's OMP classes.
  * \param[in] requested the number asked for; 0 for one per processor
  * \return \a requested, or the number of processors for 0 (1 without OpenMP)
  */
inline unsigned int
resolveThreadCount (unsigned int requested)
{
  if (requested != 0)
    return requested;
#ifdef _OPENMP
  return static_cast<unsigned int> (omp_get_num_procs ());
#else
  return 1;
#endif
}
} // namespace isomatch
} // namespace pcl
