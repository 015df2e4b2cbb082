// pcl_isomatch_spectral_study: the spectral signature's parameters on a collection, one at a time
// around the defaults, each scored for every weight of the ShapeDNA term, chosen on the
// even-numbered shapes of every class and scored on the odd-numbered ones.
//   pcl_isomatch_spectral_study DATA_DIR OUT.md
// DATA_DIR is a folder of meshes (class = name without trailing digits). Every shape is loaded as
// the apps load it; its eigenpairs (of its mesh) and reference points are computed once and each
// setting assembles its signatures from them (assembleSpectralSignature), so the study measures
// the signature's settings, not rounding between runs.
#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/linear_assignment.h>
#include <pcl_isomatch/retrieval/dissimilarity_matrix.h>
#include <pcl_isomatch/retrieval/retrieval.h>
#include <pcl_isomatch/spectral_descriptors.h>
#include <pcl_isomatch/spectral_matching.h>
#include <pcl_isomatch/spectral_signature.h>
#include <pcl_isomatch/surface_loading.h>

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace pcl::isomatch;

// The most eigenpairs any setting sums over.
constexpr int kMostEigenpairs = 101;
// The weights of the ShapeDNA term scored for every setting: powers of two across the range where
// either part dominates (δh of the rows is tenths, a ShapeDNA distance units).
const std::vector<double> kSpectrumWeights = {0,   1.0 / 256, 1.0 / 128, 1.0 / 64, 1.0 / 32, 1.0 / 16, 0.125, 0.25,
                                              0.5, 1,         2,         4,        8,        16,       64};

struct Shape
{
  std::string name, label;
  pcl::PointCloud<pcl::PointNormal>::Ptr points;
  pcl::PolygonMesh::ConstPtr mesh;
  double area = 0.0;
  LaplacianEigenpairs eigenpairs;
  std::map<int, std::vector<pcl::index_t>> references; // by N
};

// How two rows are compared before the exact assignment: the library's χ² of rows summing to 1,
// or squared Euclidean distances of the rows as they are or scaled to unit length.
enum class RowCost
{
  kChiSquare,
  kSquaredEuclidean,
  kSquaredEuclideanUnitLength
};

struct Setting
{
  std::string family, value;
  SpectralSignatureParameters parameters;
  RowCost cost = RowCost::kChiSquare;
};

bool
isEven (const std::string &name)
{
  std::size_t end = name.size ();
  while (end > 0 && std::isdigit (static_cast<unsigned char> (name[end - 1])))
    --end;
  return end < name.size () && std::stoi (name.substr (end)) % 2 == 0;
}

// One family per parameter, each value with the others at their defaults.
std::vector<Setting>
settings ()
{
  const SpectralSignatureParameters defaults;
  std::vector<Setting> all;
  const auto add = [&all, &defaults] (const std::string &family, const std::string &value,
                                      const std::function<void (SpectralSignatureParameters &)> &change,
                                      RowCost cost = RowCost::kChiSquare) {
    SpectralSignatureParameters p = defaults;
    change (p);
    all.push_back ({family, value, p, cost});
  };
  for (const int n : {32, 64, 128, 256, 512, 1024})
    add ("N (reference points)", std::to_string (n), [n] (auto &p) { p.reference.reference_points = n; });
  for (const int pairs : {26, 51, 101})
    add ("eigenpairs summed by the heat kernel", std::to_string (pairs), [pairs] (auto &p) { p.eigenpairs = pairs; });
  for (const int times : {4, 8, 16})
    add ("T (diffusion times per row)", std::to_string (times), [times] (auto &p) { p.heat_kernel_times = times; });
  for (const double share : {0.05, 0.25, 1.0, 4.0})
  {
    std::ostringstream value;
    value << share;
    add ("longest time (× 4 ln 10 / λ̃₁)", value.str (), [share] (auto &p) { p.longest_time_share = share; });
  }
  add ("rows", "heat kernel, T = " + std::to_string (defaults.heat_kernel_times), [] (auto &) {});
  for (const int pairs : {51, 101})
    for (const int energies : {8, 16, 32})
      add ("rows", "wave kernel, E = " + std::to_string (energies) + ", " + std::to_string (pairs) + " pairs",
           [energies, pairs] (auto &p) {
             p.row_kind = SpectralRowKind::WAVE_KERNEL;
             p.wave_kernel_energies = energies;
             p.eigenpairs = pairs;
           });
  const std::string costs = "row cost (heat kernel rows, exact assignment)";
  add (costs, "χ² of rows summing to 1", [] (auto &) {});
  add (
      costs, "squared Euclidean of rows summing to 1", [] (auto &) {}, RowCost::kSquaredEuclidean);
  add (
      costs, "squared Euclidean of rows of unit length", [] (auto &) {}, RowCost::kSquaredEuclideanUnitLength);
  for (const int k : {10, 20, 30, 50})
    add ("K (ShapeDNA eigenvalues)", std::to_string (k), [k] (auto &p) { p.spectrum_eigenvalues = k; });
  return all;
}

// δh of every pair under a squared Euclidean row cost: the sum of the optimal assignment's costs.
bool
squaredEuclideanDissimilarity (const std::vector<SpectralSignature> &signatures, bool unit_length,
                               Eigen::MatrixXd &dissimilarity, std::string &error)
{
  std::vector<Eigen::MatrixXf> rows;
  for (const SpectralSignature &signature : signatures)
  {
    Eigen::MatrixXf r = signature.rows;
    if (unit_length)
      r = r.array ().colwise () / r.rowwise ().norm ().array ();
    rows.push_back (r);
  }
  const auto n = static_cast<std::ptrdiff_t> (signatures.size ());
  dissimilarity = Eigen::MatrixXd::Zero (n, n);
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    for (std::ptrdiff_t j = i + 1; j < n; ++j)
    {
      const Eigen::MatrixXf &a = rows[static_cast<std::size_t> (i)], &b = rows[static_cast<std::size_t> (j)];
      RowMajorMatrixXf cost (a.rows (), b.rows ());
      for (Eigen::Index r = 0; r < a.rows (); ++r)
        for (Eigen::Index c = 0; c < b.rows (); ++c)
          cost (r, c) = (a.row (r) - b.row (c)).squaredNorm ();
      std::vector<int> assignment;
      double total = 0.0;
      std::string pair_error;
      if (!solveLinearAssignment (cost, assignment, total, pair_error))
      {
#pragma omp critical(study_error)
        {
          failed = true;
          error = pair_error;
        }
      }
      dissimilarity (i, j) = dissimilarity (j, i) = total;
    }
  return !failed;
}

Eigen::MatrixXd
subMatrix (const Eigen::MatrixXd &matrix, const std::vector<int> &members)
{
  Eigen::MatrixXd sub (members.size (), members.size ());
  for (std::size_t i = 0; i < members.size (); ++i)
    for (std::size_t j = 0; j < members.size (); ++j)
      sub (i, j) = matrix (members[i], members[j]);
  return sub;
}

struct Scores
{
  RetrievalScores even, odd, all;
};

// The scores of one matrix; its labels come from a collection of at least two per class, so
// a refusal is a bug of this study, which then stops before writing anything.
RetrievalScores
scored (const Eigen::MatrixXd &matrix, const std::vector<std::string> &labels)
{
  RetrievalScores scores;
  std::string error;
  if (!evaluateRetrieval (matrix, labels, scores, error))
  {
    std::fprintf (stderr, "pcl_isomatch_spectral_study: %s\n", error.c_str ());
    std::exit (1);
  }
  return scores;
}

Scores
score (const Eigen::MatrixXd &matrix, const std::vector<Shape> &shapes)
{
  std::vector<int> even, odd, everyone;
  std::vector<std::string> even_labels, odd_labels, labels;
  for (int s = 0; s < static_cast<int> (shapes.size ()); ++s)
  {
    (isEven (shapes[s].name) ? even : odd).push_back (s);
    (isEven (shapes[s].name) ? even_labels : odd_labels).push_back (shapes[s].label);
    everyone.push_back (s);
    labels.push_back (shapes[s].label);
  }
  return {scored (subMatrix (matrix, even), even_labels), scored (subMatrix (matrix, odd), odd_labels),
          scored (matrix, labels)};
}

std::string
percent (double fraction)
{
  char text[16];
  std::snprintf (text, sizeof (text), "%.1f", 100.0 * fraction);
  return text;
}

std::string
weightName (double weight)
{
  std::ostringstream name;
  name << weight;
  return name.str ();
}

bool
loadShapes (const std::string &folder, std::vector<Shape> &shapes, std::string &error)
{
  std::vector<std::string> files;
  for (const auto &entry : std::filesystem::directory_iterator (folder))
    if (entry.path ().extension () == ".ply" || entry.path ().extension () == ".off" ||
        entry.path ().extension () == ".obj")
      files.push_back (entry.path ().string ());
  std::sort (files.begin (), files.end ());
  if (files.empty ())
  {
    error = "'" + folder + "' holds no meshes (.ply/.off/.obj); give the TOSCA folder";
    return false;
  }
  shapes.resize (files.size ());
  SpectralSignatureParameters most;
  most.eigenpairs = kMostEigenpairs;
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t> (files.size ()); ++s)
  {
    Shape &shape = shapes[static_cast<std::size_t> (s)];
    const std::string &file = files[static_cast<std::size_t> (s)];
    shape.name = std::filesystem::path (file).stem ().string ();
    shape.label = classFromFileName (file);
    shape.points.reset (new pcl::PointCloud<pcl::PointNormal>);
    SurfaceLoadingReport report;
    std::string shape_error;
    bool ok = loadSurface (file, SurfaceLoadingOptions (), *shape.points, shape_error, &report) &&
              computeSurfaceEigenpairs (shape.points, report.mesh, most, shape.eigenpairs, shape_error);
    shape.mesh = report.mesh;
    shape.area = report.mesh_area;
    SignatureParameters reference = spectralReferenceParameters (most);
    reference.threads = 1;
    for (const int n : {32, 64, 128, 256, 512, 1024})
    {
      if (!ok)
        break;
      reference.reference_points = n;
      SignatureResult result;
      ok = computeSignature (shape.points, reference, result, shape_error);
      shape.references[n] = result.reference_indices;
    }
#pragma omp critical(study_progress)
    {
      if (!ok)
      {
        failed = true;
        error = file + ": " + shape_error;
      }
      std::fprintf (stderr, "  %s\n", shape.name.c_str ());
    }
  }
  return !failed;
}
} // namespace

int
main (int argc, char **argv)
{
  if (argc != 3)
  {
    std::fprintf (stderr,
                  "usage: %s DATA_DIR OUT.md: DATA_DIR a folder of meshes (class = name without trailing "
                  "digits)\n",
                  argv[0]);
    return 1;
  }
  std::vector<Shape> shapes;
  std::string error;
  if (!loadShapes (argv[1], shapes, error))
  {
    std::fprintf (stderr, "%s\n", error.c_str ());
    return 1;
  }

  std::ostringstream md;
  md << "# Parameter study of the spectral signature\n\n"
     << "Generated by `pcl_isomatch_spectral_study DATA_DIR docs/SPECTRAL_STUDY.md` (`bench/spectral_study.sh`) on "
     << shapes.size () << " meshes. Each family changes one setting of `SpectralSignatureParameters` "
     << "(the others at their defaults; the default value in **bold**) and scores every weight ws of the "
     << "ShapeDNA term (δh of the rows + ws × ShapeDNA distance), from 0 (*rows alone*) to 64; "
     << "*ShapeDNA alone* is the K eigenvalues without the rows. The chosen ws is the middle of the weights "
     << "with the highest first tier on the even half. *even* are the even-numbered shapes of every class (cat0, cat2, "
        "…) queried among themselves, "
     << "which choose; *odd* the others, which only score (a class of one there is ranked, never a query). "
     << "Meshes give their own cotangent Laplacian; the reference points are farthest points of the eSIG of "
     << "30,000 surfels, as in the apps. Scores are in percent.\n\n";
  const SpectralSignatureParameters defaults;
  const std::string default_description = describeSpectralSignatureParameters (defaults);
  std::string family, default_weights;
  for (const Setting &setting : settings ())
  {
    std::vector<SpectralSignature> signatures (shapes.size ());
    for (std::size_t s = 0; s < shapes.size (); ++s)
      assembleSpectralSignature (*shapes[s].points, shapes[s].mesh, shapes[s].eigenpairs,
                                 shapes[s].references.at (setting.parameters.reference.reference_points),
                                 shapes[s].area, setting.parameters, signatures[s]);
    Eigen::MatrixXd rows, spectra = Eigen::MatrixXd::Zero (shapes.size (), shapes.size ());
    SpectralMatchingWeights rows_alone;
    rows_alone.spectrum = 0.0;
    const bool computed = setting.cost == RowCost::kChiSquare
                              ? computeSpectralDissimilarityMatrix (signatures, rows_alone, 0, rows, error)
                              : squaredEuclideanDissimilarity (
                                    signatures, setting.cost == RowCost::kSquaredEuclideanUnitLength, rows, error);
    if (!computed)
    {
      std::fprintf (stderr, "%s\n", error.c_str ());
      return 1;
    }
    for (std::size_t i = 0; i < shapes.size (); ++i)
      for (std::size_t j = 0; j < shapes.size (); ++j)
        spectra (i, j) = shapeDNADistance (signatures[i].spectrum, signatures[j].spectrum);
    if (setting.family != family)
    {
      family = setting.family;
      md << "\n## " << family << "\n\n"
         << "| value | rows alone (ws = 0), FT even / odd | ShapeDNA alone, FT even / odd | ws chosen on even (ties) | "
            "FT even / odd at it | all NN / FT / ST at it |\n|---|---|---|---|---|---|\n";
    }
    const bool is_default = describeSpectralSignatureParameters (setting.parameters) == default_description &&
                            setting.cost == RowCost::kChiSquare;
    std::vector<Scores> by_weight;
    for (const double weight : kSpectrumWeights)
      by_weight.push_back (score (rows + weight * spectra, shapes));
    const Scores alone = score (spectra, shapes);
    double best = -1.0;
    for (const Scores &scores : by_weight)
      best = std::max (best, scores.even.first_tier);
    std::vector<std::size_t> ties;
    for (std::size_t w = 0; w < by_weight.size (); ++w)
      if (by_weight[w].even.first_tier == best)
        ties.push_back (w);
    const std::size_t chosen = ties[ties.size () / 2];
    std::string tie_list;
    for (const std::size_t w : ties)
      tie_list += (tie_list.empty () ? "" : ", ") + weightName (kSpectrumWeights[w]);
    const Scores &at = by_weight[chosen];
    md << "| " << (is_default ? "**" : "") << setting.value << (is_default ? "**" : "") << " | "
       << percent (by_weight[0].even.first_tier) << " / " << percent (by_weight[0].odd.first_tier) << " | "
       << percent (alone.even.first_tier) << " / " << percent (alone.odd.first_tier) << " | "
       << weightName (kSpectrumWeights[chosen]) << " (" << tie_list << ") | " << percent (at.even.first_tier) << " / "
       << percent (at.odd.first_tier) << " | " << percent (at.all.nearest_neighbour) << " / "
       << percent (at.all.first_tier) << " / " << percent (at.all.second_tier) << " |\n";
    if (is_default)
    {
      std::ostringstream weights;
      weights << "\nThe defaults, every weight (NN / FT / ST; the library's ws is " << kDefaultSpectrumWeight
              << "):\n\n| ws | even | odd | all |\n|---|---|---|---|\n";
      const auto triple = [] (const RetrievalScores &r) {
        return percent (r.nearest_neighbour) + " / " + percent (r.first_tier) + " / " + percent (r.second_tier);
      };
      for (std::size_t w = 0; w < by_weight.size (); ++w)
        weights << "| " << weightName (kSpectrumWeights[w]) << " | " << triple (by_weight[w].even) << " | "
                << triple (by_weight[w].odd) << " | " << triple (by_weight[w].all) << " |\n";
      weights << "| ShapeDNA alone | " << triple (alone.even) << " | " << triple (alone.odd) << " | "
              << triple (alone.all) << " |\n";
      default_weights = weights.str ();
    }
    std::fprintf (stderr, "%s = %s done\n", setting.family.c_str (), setting.value.c_str ());
  }
  md << default_weights;
  if (!writeTextFileAtomically (argv[2], md.str (), error))
  {
    std::fprintf (stderr, "%s\n", error.c_str ());
    return 1;
  }
  return 0;
}
