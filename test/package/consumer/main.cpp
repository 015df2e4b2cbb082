// A user's program: a signature of a sampled sphere through the installed package, matched
// against itself. Self-matching must give dissimilarity 0.
#include <pcl_isomatch/gdm_histogram_signature.h>
#include <pcl_isomatch/histogram_correspondence_estimation.h>

#include <cmath>
#include <iostream>

int
main ()
{
  // The default rows: 16 bins, 16 local bins and 16 spectrum values, as the apps write them.
  using Row = pcl::isomatch::GDMHistogram<pcl::isomatch::kDefaultSignatureColumns>;
  using Signature = pcl::PointCloud<Row>;
  pcl::PointCloud<pcl::PointNormal>::Ptr sphere (new pcl::PointCloud<pcl::PointNormal>);
  // A Fibonacci lattice: evenly spread points with their exact outward normals.
  const int count = 4000;
  const float golden_angle = static_cast<float> (M_PI * (3.0 - std::sqrt (5.0)));
  for (int i = 0; i < count; ++i)
  {
    pcl::PointNormal p;
    const float z = 1.f - 2.f * (static_cast<float> (i) + 0.5f) / count;
    const float r = std::sqrt (1.f - z * z);
    p.x = p.normal_x = r * std::cos (golden_angle * i);
    p.y = p.normal_y = r * std::sin (golden_angle * i);
    p.z = p.normal_z = z;
    sphere->push_back (p);
  }

  pcl::isomatch::GDMHistogramSignature<pcl::PointNormal, pcl::PointNormal> estimation;
  estimation.setInputCloud (sphere);
  estimation.setInputNormals (sphere);
  estimation.setNumberOfReferencePoints (64);
  Signature::Ptr signature (new Signature);
  estimation.compute (*signature);
  if (signature->size () != 64)
  {
    std::cerr << "signature has " << signature->size () << " rows, expected 64\n";
    return 1;
  }

  pcl::isomatch::HistogramCorrespondenceEstimation<Row> matcher;
  matcher.setInputSource (signature);
  matcher.setInputTarget (signature);
  pcl::Correspondences correspondences;
  matcher.determineCorrespondences (correspondences);
  std::cout << "correspondences: " << correspondences.size () << "\n";
  std::cout << "dissimilarity: " << matcher.getDissimilarity () << "\n";
  return correspondences.size () == 64 ? 0 : 1;
}
