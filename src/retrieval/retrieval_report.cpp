#include <pcl_isomatch/atomic_file.h>
#include <pcl_isomatch/retrieval/retrieval_report.h>

#include <pcl/io/png_io.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace pcl
{
namespace isomatch
{
namespace
{
std::string
percent (double fraction)
{
  char text[32];
  std::snprintf (text, sizeof (text), "%.1f", 100.0 * fraction);
  return text;
}
} // namespace

bool
saveMetricsCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error)
{
  std::ostringstream csv;
  csv << "method,NN,FT,ST,P50,P100\n";
  for (const auto &m : methods)
    csv << m.name << ',' << percent (m.scores.nearest_neighbour) << ',' << percent (m.scores.first_tier) << ','
        << percent (m.scores.second_tier) << ',' << percent (m.scores.p50) << ',' << percent (m.scores.p100) << '\n';
  return writeTextFileAtomically (path, csv.str (), error);
}

bool
savePerClassCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error)
{
  std::ostringstream csv;
  csv << "method,class,members,NN,FT,ST,P50,P100\n";
  for (const auto &m : methods)
    for (const auto &[label, c] : m.scores.per_class)
      csv << m.name << ',' << label << ',' << c.members << ',' << percent (c.nearest_neighbour) << ','
          << percent (c.first_tier) << ',' << percent (c.second_tier) << ',' << percent (c.p50) << ','
          << percent (c.p100) << '\n';
  return writeTextFileAtomically (path, csv.str (), error);
}

bool
saveTimingsCSV (const std::string &path, const std::vector<MethodScores> &methods, std::string &error)
{
  std::ostringstream csv;
  csv << "method,describe_seconds,matrix_seconds\n";
  for (const auto &m : methods)
    csv << m.name << ',' << m.describe_seconds << ',' << m.matrix_seconds << '\n';
  return writeTextFileAtomically (path, csv.str (), error);
}

bool
saveDissimilarityImage (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                        const std::vector<std::string> &labels, int cell, std::string &error)
{
  if (dissimilarity.cols () != dissimilarity.rows ())
  {
    error = "cannot draw '" + path + "': the matrix is empty, not square or not labelled";
    return false;
  }
  return saveDissimilarityImage (path, dissimilarity, labels, labels, cell, error);
}

bool
saveDissimilarityImage (const std::string &path, const Eigen::MatrixXd &dissimilarity,
                        const std::vector<std::string> &row_labels, const std::vector<std::string> &column_labels,
                        int cell, std::string &error)
{
  const int rows = static_cast<int> (dissimilarity.rows ()), columns = static_cast<int> (dissimilarity.cols ());
  if (rows == 0 || columns == 0 || static_cast<int> (row_labels.size ()) != rows ||
      static_cast<int> (column_labels.size ()) != columns || cell < 1)
  {
    error = "cannot draw '" + path + "': the matrix is empty or not labelled";
    return false;
  }
  const double maximum = std::max (dissimilarity.maxCoeff (), 1e-300);
  const int width = columns * cell, height = rows * cell;
  std::vector<unsigned char> rgb (static_cast<std::size_t> (width) * height * 3);
  const auto classStartsAt = [] (const std::vector<std::string> &labels, int i) {
    return i > 0 && labels[i] != labels[i - 1];
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const int i = y / cell, j = x / cell;
      const auto grey =
          static_cast<unsigned char> (255.0 * std::clamp (dissimilarity (i, j) / maximum, 0.0, 1.0) + 0.5);
      const bool separator =
          (y % cell == 0 && classStartsAt (row_labels, i)) || (x % cell == 0 && classStartsAt (column_labels, j));
      unsigned char *pixel = &rgb[(static_cast<std::size_t> (y) * width + x) * 3];
      pixel[0] = separator ? 220 : grey;
      pixel[1] = separator ? 30 : grey;
      pixel[2] = separator ? 30 : grey;
    }
  return writeFileAtomically (
      path,
      [&] (const std::string &temporary) {
        // pcl::io::saveRgbPNGFile reports nothing, so success is a non-empty file.
        pcl::io::saveRgbPNGFile (temporary, rgb.data (), width, height);
        std::error_code ec;
        return std::filesystem::file_size (temporary, ec) > 0 && !ec;
      },
      error);
}

bool
savePrecisionRecallSVG (const std::string &path, const std::vector<MethodScores> &methods, std::string &error)
{
  // Plot area: 60..460 × 20..420 pixels, recall on x, precision on y, both 0..1.
  const double left = 60, top = 20, size = 400;
  const char *colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                           "#8c564b", "#e377c2", "#7f7f7f", "#17becf"};
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='680' height='470' font-family='sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  for (int t = 0; t <= 10; ++t)
  {
    const double x = left + size * t / 10.0, y = top + size - size * t / 10.0;
    svg << "<line x1='" << x << "' y1='" << top << "' x2='" << x << "' y2='" << top + size << "' stroke='#eee'/>\n"
        << "<line x1='" << left << "' y1='" << y << "' x2='" << left + size << "' y2='" << y << "' stroke='#eee'/>\n"
        << "<text x='" << x << "' y='" << top + size + 16 << "' text-anchor='middle'>" << t / 10.0 << "</text>\n"
        << "<text x='" << left - 8 << "' y='" << y + 4 << "' text-anchor='end'>" << t / 10.0 << "</text>\n";
  }
  svg << "<rect x='" << left << "' y='" << top << "' width='" << size << "' height='" << size
      << "' fill='none' stroke='black'/>\n"
      << "<text x='" << left + size / 2 << "' y='" << top + size + 36 << "' text-anchor='middle'>recall</text>\n"
      << "<text x='16' y='" << top + size / 2 << "' text-anchor='middle' transform='rotate(-90 16 " << top + size / 2
      << ")'>precision</text>\n";
  for (std::size_t m = 0; m < methods.size (); ++m)
  {
    const auto &scores = methods[m].scores;
    const char *colour = colours[m % (sizeof (colours) / sizeof (colours[0]))];
    svg << "<polyline fill='none' stroke-width='2' stroke='" << colour << "' points='";
    for (std::size_t k = 0; k < scores.recall.size (); ++k)
      svg << left + size * scores.recall[k] << ',' << top + size - size * scores.precision[k] << ' ';
    svg << "'/>\n";
    const double y = top + 14 + 18 * static_cast<double> (m);
    svg << "<line x1='" << left + size + 16 << "' y1='" << y - 4 << "' x2='" << left + size + 36 << "' y2='" << y - 4
        << "' stroke-width='2' stroke='" << colour << "'/>\n"
        << "<text x='" << left + size + 42 << "' y='" << y << "'>" << methods[m].title << " (FT "
        << percent (scores.first_tier) << ")</text>\n";
  }
  svg << "</svg>\n";
  return writeTextFileAtomically (path, svg.str (), error);
}
} // namespace isomatch
} // namespace pcl
