#pragma once

#include "bench_options.h"

#include <pcl_isomatch/geodesic_graph.h>
#include <pcl_isomatch/retrieval/synthetic_shapes.h>
#include <pcl_isomatch/signature_matrix.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl
{
namespace isomatch
{
namespace bench
{
/** \brief The surfaces and signatures the benchmarks measure, computed with the library itself.
  *
  * Shapes come from the TOSCA folder when one is given, else from the synthetic collection
  * (makeSyntheticCollection with its defaults). Signatures are computed once per process and kept
  * in the cache folder as .pcd files, so later runs only read them.
  */
class BenchmarkInputs
{
public:
  /** \brief Bins of every benchmarked signature (the paper's B). */
  static constexpr int kBins = 16;
  /** \brief Surfels drawn from each mesh for the matched and retrieved signatures. */
  static constexpr std::size_t kSignatureSamples = 30000;
  /** \brief N of the collection's signatures (the retrieval target is set at N = 256). */
  static constexpr int kCollectionReferencePoints = 256;

  explicit BenchmarkInputs (const BenchOptions &options);

  /** \brief True when a TOSCA folder was given. */
  bool
  hasData () const
  {
    return !options_.data_folder.empty ();
  }

  /** \brief "TOSCA" or "synthetic collection", for the benchmark context. */
  std::string
  sourceName () const;

  /** \brief The shape BM_Signature samples (cat0, or figure0 of the synthetic collection). */
  std::string
  signatureShape () const;

  /** \brief The two shapes BM_Match matches (cat0 and cat1, or figure0 and figure1). */
  std::pair<std::string, std::string>
  matchShapes () const;

  /** \brief Sample \a points surfels of a shape, as loadSurface does for a mesh file.
    * \param[in] shape a file stem of the data folder, or a member of the synthetic collection
    * \param[in] points the number of surfels
    * \param[out] surface the oriented points
    * \param[out] error one line, set when false is returned
    */
  bool
  sampleShape (const std::string &shape, std::size_t points, pcl::PointCloud<pcl::PointNormal> &surface,
               std::string &error);

  /** \brief The eSIG, with the default signature parameters, of the signature shape sampled at
    * \a points surfels: the graph the shortest-path and quantile benchmarks run on.
    * \param[out] graph the eSIG
    * \param[out] error one line, set when false is returned
    */
  bool
  signatureESIG (std::size_t points, GeodesicGraph &graph, std::string &error);

  /** \brief The two BM_Match signatures at N reference points, kSignatureSamples surfels, kBins bins.
    * \param[in] reference_points N
    * \param[in] paper_variant the paper's method (rows of B columns) instead of the default
    * signature (B bins, local bins and spectrum values per row)
    * \param[out] x, y the signatures of matchShapes (); valid as long as this object
    * \param[out] error one line, set when false is returned
    */
  bool
  matchSignatures (int reference_points, bool paper_variant, const RowMajorMatrixXf *&x, const RowMajorMatrixXf *&y,
                   std::string &error);

  /** \brief The kCollectionReferencePoints signatures of every *.ply of the data folder, in file name order.
    * \param[out] signatures one signature per shape; valid as long as this object
    * \param[out] names the file stems, in the same order
    * \param[out] error one line, set when false is returned (also when there is no data folder)
    */
  bool
  collectionSignatures (const std::vector<RowMajorMatrixXf> *&signatures, const std::vector<std::string> *&names,
                        std::string &error);

private:
  /** \brief The signature of one shape, read from the cache or computed and written there. */
  bool
  cachedSignature (const std::string &shape, int reference_points, bool paper_variant, RowMajorMatrixXf &signature,
                   std::string &error);

  BenchOptions options_;
  std::vector<SyntheticShape> synthetic_;
  std::map<std::pair<int, bool>, std::pair<RowMajorMatrixXf, RowMajorMatrixXf>> match_signatures_;
  std::vector<RowMajorMatrixXf> collection_;
  std::vector<std::string> collection_names_;
};
} // namespace bench
} // namespace isomatch
} // namespace pcl
