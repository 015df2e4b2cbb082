// Fuzz target: arbitrary bytes as a small oriented point cloud and signature settings, through
// computeSignature and matchSignatures. The cloud goes to computeSignature as it is, without
// loadSurface's cleaning, so NaN, infinite, coincident points and zero normals reach every stage;
// the reference points must be usable points at distinct places.
//
// Layout: byte 0 → N (2…17), byte 1 → B (1…16), byte 2 → k (1…8), byte 3 → flags (bit 0
// uniform sampling, bit 1 raw float coordinates, bits 2–3 the normal angle), byte 4 → seed; then
// one point per 6 bytes (int8 x y z nx ny nz, coordinates / 16) or, with raw floats, per 24
// bytes (six float32). At most 400 points.
#include <pcl_isomatch/signature_matching.h>
#include <pcl_isomatch/signature_pipeline.h>

#include "fuzz_input.h"

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <tuple>

namespace
{
constexpr std::size_t kHeaderBytes = 5;
constexpr std::size_t kMaxPoints = 400;

pcl::PointCloud<pcl::PointNormal>::Ptr
cloudFromBytes (const std::uint8_t *data, std::size_t size, bool raw_floats)
{
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  const std::size_t stride = raw_floats ? 6 * sizeof (float) : 6;
  for (std::size_t offset = 0; offset + stride <= size && cloud->size () < kMaxPoints; offset += stride)
  {
    float values[6];
    if (raw_floats)
      std::memcpy (values, data + offset, sizeof (values));
    else
      for (int v = 0; v < 6; ++v)
        values[v] = static_cast<float> (static_cast<std::int8_t> (data[offset + v])) / (v < 3 ? 16.f : 1.f);
    pcl::PointNormal p;
    p.x = values[0];
    p.y = values[1];
    p.z = values[2];
    p.normal_x = values[3];
    p.normal_y = values[4];
    p.normal_z = values[5];
    p.curvature = 0.f;
    cloud->push_back (p);
  }
  return cloud;
}

void
checkSignature (const pcl::isomatch::SignatureResult &result, const pcl::isomatch::SignatureParameters &parameters,
                const pcl::PointCloud<pcl::PointNormal> &cloud)
{
  const std::size_t points = cloud.size ();
  using pcl::isomatch::fuzz::require;
  const auto &signature = result.signature;
  require (signature.rows () == parameters.reference_points &&
               signature.cols () == pcl::isomatch::signatureColumns (parameters),
           "N rows of B bins, the local bins and the spectrum values");
  require (signature.allFinite () && (signature.array () >= 0.f).all (), "finite, non-negative bins");
  for (Eigen::Index i = 0; i < signature.rows (); ++i)
  {
    require (std::abs (signature.row (i).head (parameters.bins).sum () - 1.f) < 1e-4f, "every histogram sums to 1");
    if (parameters.local_bins > 0)
      require (std::abs (signature.row (i).segment (parameters.bins, parameters.local_bins).sum () - 1.f) < 1e-4f,
               "every local histogram sums to 1");
    require (signature.row (i).tail (parameters.spectrum_values).sum () <= 1.f + 1e-4f,
             "the spectrum values sum to at most 1");
  }
  require (result.reference_indices.size () == static_cast<std::size_t> (parameters.reference_points),
           "N reference points");
  const std::set<pcl::index_t> distinct (result.reference_indices.begin (), result.reference_indices.end ());
  require (distinct.size () == result.reference_indices.size (), "distinct reference points");
  std::set<std::tuple<float, float, float>> places;
  for (const auto index : result.reference_indices)
  {
    require (index >= 0 && static_cast<std::size_t> (index) < points, "reference points are cloud indices");
    const auto &p = cloud[index];
    const float normal_length = p.getNormalVector3fMap ().norm ();
    require (pcl::isFinite (p) && std::isfinite (normal_length) && normal_length > 0.f,
             "reference points are usable points");
    places.emplace (p.x, p.y, p.z);
  }
  require (places.size () == result.reference_indices.size (), "reference points lie at distinct places");
  require (result.gdm.maxCoeff () > 0.f, "the reference points span a distance");
}
} // namespace

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t *data, std::size_t size)
{
  using pcl::isomatch::fuzz::require;
  if (size < kHeaderBytes)
    return 0;
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);
  // Bit 4 of byte 3 picks the paper's method or the default (surface histograms and extras).
  pcl::isomatch::SignatureParameters parameters =
      (data[3] & 16) ? pcl::isomatch::paperSignatureParameters () : pcl::isomatch::SignatureParameters ();
  parameters.reference_points = 2 + data[0] % 16;
  parameters.spectrum_values = std::min (parameters.spectrum_values, parameters.reference_points);
  parameters.bins = 1 + data[1] % 16;
  parameters.k = 1 + data[2] % 8;
  parameters.sampling =
      (data[3] & 1) ? pcl::isomatch::SamplingMethod::UNIFORM : pcl::isomatch::SamplingMethod::FARTHEST_POINT;
  // The smallest angle joins (almost) no surfels: the graph falls apart.
  const float angles[] = {1e-6f, 0.5f, static_cast<float> (M_PI / 2), static_cast<float> (M_PI)};
  parameters.max_normal_angle = angles[(data[3] >> 2) & 3];
  parameters.seed = data[4];
  const auto cloud = cloudFromBytes (data + kHeaderBytes, size - kHeaderBytes, (data[3] & 2) != 0);

  // Results must not depend on the thread count: compute on one thread and on two.
  pcl::isomatch::SignatureResult results[2];
  bool computed[2];
  std::string errors[2];
  for (int run = 0; run < 2; ++run)
  {
    parameters.threads = run + 1;
    computed[run] = pcl::isomatch::computeSignature (cloud, parameters, results[run], errors[run]);
  }
  require (computed[0] == computed[1], "success does not depend on the thread count");
  if (!computed[0])
  {
    require (!errors[0].empty () && errors[0].find ('\n') == std::string::npos, "a refusal is one non-empty line");
    require (errors[0] == errors[1], "the error does not depend on the thread count");
    return 0;
  }
  checkSignature (results[0], parameters, *cloud);
  require (results[0].reference_indices == results[1].reference_indices, "thread count keeps the reference points");
  require ((results[0].signature.array () == results[1].signature.array ()).all (),
           "thread count keeps every bit of the signature");

  pcl::isomatch::SignatureMatch match;
  std::string error;
  require (pcl::isomatch::matchSignatures (results[0].signature, results[0].signature, match, error),
           "a signature matches itself");
  require (match.dissimilarity == 0.0, "a signature is at dissimilarity 0 from itself");
  return 0;
}
