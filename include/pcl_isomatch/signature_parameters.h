#pragma once
// The settings of the GDM signature: their defaults, rules and names, once for the library and
// the apps.
#include <pcl_isomatch/esig_estimation.h>
#include <pcl_isomatch/geodesic_fps.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl
{
namespace isomatch
{
/** \brief A setting that breaks a rule of SignatureParameters::validate (), or none. */
struct ParameterProblem
{
  /** The setting's name in signatureParameterFields () (the option without its dash); empty
    * when every rule holds. */
  std::string field;
  /** What its value must be, e.g. "between 1 and 1024". */
  std::string requirement;

  explicit operator bool () const { return !field.empty (); }
};

/** \brief The default largest number of eSIG vertices, M: a larger cloud is first thinned to at
  * most M evenly spread points (PoissonDiskThinning), and the eSIG, the reference points and the
  * GDM are computed on those.
  *
  * 30000 is the number of surfels the tools draw from a mesh by default, so their default
  * signatures are not thinned. At that density the eSIG's geodesic error (mean about 1 % on
  * the surfaces of test_esig_estimation) lies far below the width of a histogram bin (1/16 of the
  * largest distance for B = 16), while the cost of the shortest paths grows with the number of
  * points: denser clouds add time and memory, not precision. On the 76 TOSCA meshes, signatures
  * of 200000-point samples thinned to 30000 retrieve as well as those of 30000-point samples.
  */
constexpr std::size_t kDefaultMaxGraphPoints = 30000;

/** \brief Which distances each reference point's histogram counts. */
enum class HistogramSource
{
  /** The paper's: the GDM row, the distances to the N − 1 other reference points. */
  REFERENCE_POINTS,
  /** The distances to every point of the (thinned) surface: the same distribution as the GDM
    * row, estimated from thousands of points instead of N − 1, so far less noisy. */
  SURFACE
};

/** \brief Where the B equal bins of every histogram end, as a multiple of a scale of the shape
  * (so the signature stays scale-invariant). */
enum class HistogramRange
{
  /** The paper's reading: [0, largest distance]. */
  MAXIMUM,
  /** [0, kMeanRangeFactor × mean distance between reference points]; farther distances fall
    * in the last bin. The mean does not hang on one pair of extreme points. */
  MEAN
};

/** \brief The bins of HistogramRange::MEAN end at this multiple of the mean distance. */
constexpr float kMeanRangeFactor = 3.f;

/** \brief The local histograms (SignatureParameters::local_bins) describe the surface up to
  * this multiple of the mean distance between reference points. */
constexpr float kLocalRangeFactor = 0.5f;

/** \brief The settings of a GDM signature (Ruggeri & Saupe 2008, §3–§5): every default once.
  *
  * computeSignature, GDMHistogramSignature and the apps read the same struct, so a default
  * changes in one place; validate () holds the one set of rules all of them apply, and
  * signatureParameterFields () names each setting as the apps' options and the logs do.
  */
struct SignatureParameters
{
  /** The eSIG's spheres of influence reach the k-th nearest neighbour. */
  int k = kDefaultESIGNeighbours;
  /** The largest unsigned angle between the normals of two joined points, in radians. */
  float max_normal_angle = kSignatureMaxNormalAngle;
  /** N, the number of reference points and of histograms; at least 2. */
  int reference_points = GeodesicFPS::kDefaultReferencePoints;
  /** B, the number of bins of each histogram (the paper's 16). */
  int bins = 16;
  /** Farthest point (the paper's FPS) or uniform (US) sampling of the reference points. */
  SamplingMethod sampling = SamplingMethod::FARTHEST_POINT;
  /** The seed of uniform sampling. */
  unsigned seed = 0;
  /** The number of threads, 0 for one per processor; the result does not depend on it. */
  int threads = 0;
  /** M: clouds of more points are thinned to at most M before the eSIG; 0 never thins. */
  std::size_t max_graph_points = kDefaultMaxGraphPoints;
  /** What the histograms count; REFERENCE_POINTS with MAXIMUM is the paper's method. */
  HistogramSource histogram_source = HistogramSource::SURFACE;
  /** Where the histograms' bins end. */
  HistogramRange histogram_range = HistogramRange::MEAN;
  /** With HistogramSource::SURFACE, L > 0 appends to each row a second histogram of L bins:
    * the distances below kLocalRangeFactor × the mean distance alone, normalised among
    * themselves, so the shape of the surface around the point (a thin tail, a thick torso)
    * weighs as much as the global distribution. The signature then has B + L columns. */
  int local_bins = 16;
  /** With HistogramSource::SURFACE, C > 1 splits each distance bin by how central the surface
    * points in it are, in C classes of equal size (computeCentralityDistanceHistograms): the
    * global part then has B × C columns. 0 or 1: one class. */
  int centrality_classes = 0;
  /** With HistogramSource::SURFACE, S > 0 appends to every row the same S values: the GDM's
    * normalised spectrum (normalisedGDMSpectrum), a global summary of the shape. Every matched
    * pair then adds the χ² of the two spectra, so δh weighs it like the average row. */
  int spectrum_values = 16;

  /** \brief The first setting that breaks a rule, or an empty problem (see ParameterProblem).
    * The rules that need the surface (k below its number of points) are computeSignature's. */
  ParameterProblem
  validate () const;
};

/** \brief The columns of each signature row: B (times C centrality classes), then L local bins,
  * then S spectrum values. */
constexpr long long
signatureColumns (const SignatureParameters &parameters)
{
  return static_cast<long long> (parameters.bins) *
             (parameters.centrality_classes > 1 ? parameters.centrality_classes : 1) +
         parameters.local_bins + parameters.spectrum_values;
}

/** \brief The columns of a default signature's rows, the width of GDMHistogramSignature's
  * default point type. */
constexpr int kDefaultSignatureColumns = static_cast<int> (signatureColumns (SignatureParameters ()));

/** \brief Settings of the paper's method exactly (GDM row histograms over [0, max], no local
  * bins, centrality classes or spectrum, the eSIG's kPaperMaxNormalAngle), the other fields at
  * their defaults. */
SignatureParameters
paperSignatureParameters ();

/** \brief One line naming every field of \a parameters that the signature depends on (all but
  * the thread count), e.g. for the key of a descriptor cache.
  * \param[in] parameters the settings
  * \return e.g. "n=256 bins=16 k=6 angle=60 sampling=fps seed=0 graph_points=30000 histograms=surface range=mean
  * local_bins=0 centrality_classes=0 spectrum_values=0"
  */
std::string
describeSignatureParameters (const SignatureParameters &parameters);

/** \brief One setting of SignatureParameters as the apps' options and the logs name it: the one
  * table from which the apps parse, print -h and describe their settings. */
struct SignatureParameterField
{
  /** The option's name without its dash, e.g. "bins" for -bins. */
  const char *name;
  /** Its key in describeSignatureParameters, e.g. "centrality_classes" for -centrality; null
    * for the thread count, which the signature does not depend on. */
  const char *key;
  /** What it sets, for -h; '\n' starts a continuation line. */
  std::string help;
  /** Whether only the GDM histograms depend on it (the spectral signature ignores it). */
  bool gdm_only;
  /** The setting's value as the option writes it (angles in degrees, "fps", "paper"). */
  std::string (*value) (const SignatureParameters &parameters);
  /** The setting's value as describeSignatureParameters writes it; null with the key. */
  std::string (*described) (const SignatureParameters &parameters);
  /** Set the setting from the option's text; returns "" or what the text must be. Ranges are
    * validate ()'s, not checked here. */
  std::string (*assign) (const std::string &text, SignatureParameters &parameters);
};

/** \brief Every setting of SignatureParameters that the signature depends on, and the thread
  * count, in the order of -h. */
const std::vector<SignatureParameterField> &
signatureParameterFields ();

/** \brief The field of signatureParameterFields () named \a name, or null. */
const SignatureParameterField *
findSignatureParameterField (const std::string &name);
} // namespace isomatch
} // namespace pcl
