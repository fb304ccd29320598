/**
 * sulcus-fuzz: feed mutated copies of valid input files to every reader of
 * sulcus and check that each either reads the file into a consistent result
 * or refuses it with one InputError line that names the file.
 *
 *   sulcus-fuzz [--mutations N] [--seed S] [--timing] [--verbose]
 *               [--work DIR] SEEDS.txt
 *
 * SEEDS.txt has one line "FORMAT FILE" per seed input (FILE relative to the
 * folder of SEEDS.txt; '#' starts a comment). For each seed, N mutants are
 * made (1 to 4 of: bit flips, byte replacements, deletions and duplications
 * of short ranges, truncation, numbers replaced by extreme ones, binary
 * words overwritten by extreme integers, lines swapped) from a generator
 * seeded by S and the seed's position, so that a run is repeatable. A
 * mutant is written under the seed's own file name (readers tell formats by
 * extension or magic number) and read by the FORMAT's path:
 *
 *   surface      read_surface() and check_closed_surface()
 *   volume       read_tet_mesh(), orient_tetrahedra(), the removal of
 *                pinched tetrahedra and split_into_hexahedra()
 *   vertex-data  read_vertex_data()
 *   landmarks    read_landmark_file() for a surface of 1000 vertices
 *   parameters   ParameterReader::read_file(), ProblemParameters and the
 *                dimension-dependent parameters (the set-up of the first
 *                stage, as sulcus --validate does)
 *
 * Outcomes: accepted (then the result is checked: finite coordinates,
 * indices in range), rejected (an InputError with one line naming the
 * file), and findings: any other exception, an accepted but inconsistent
 * result, or an unclear error line. A finding's input is kept in
 * DIR/findings. A crash is found by the sanitizers (benchmarks/fuzz/run.sh
 * builds with them): the input being read is always DIR/FORMAT/FILE. A
 * mutant that takes longer than 20 s is a hang: its name is printed and
 * the driver exits with code 4. Exit code 1 when there are findings.
 */

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/input_error.h>
#include <sulcus/base/parameter_reader.h>
#include <sulcus/geometry/tet_mesh.h>
#include <sulcus/morph/landmark_map.h>
#include <sulcus/simulator/problem_parameters.h>
#include <sulcus/simulator/simulator.h>
#include <sulcus/surface/surface_checks.h>
#include <sulcus/surface/surface_mesh.h>
#include <sulcus/surface/volume_mesh.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace sulcus;
  namespace fs = std::filesystem;

  /** A repeatable stream of random numbers. */
  class Random
  {
  public:
    explicit Random(const std::uint64_t seed)
        : engine(seed)
    {
    }

    /** A number in [0, n) (n > 0). */
    std::size_t
    below(const std::size_t n)
    {
      return engine() % n;
    }

  private:
    std::mt19937_64 engine;
  };

  /** Numbers that readers must survive in place of a count or a value. */
  const char *const extreme_numbers[] = {"-1",
                                         "0",
                                         "4294967295",
                                         "4294967296",
                                         "2147483648",
                                         "1e308",
                                         "-1e308",
                                         "1e-320",
                                         "nan",
                                         "inf",
                                         "-0",
                                         "99999999999999999999",
                                         "0x10",
                                         "1.5",
                                         "18446744073709551615"};

  /** Bytes that change how a text file tokenises. */
  const char special_bytes[] = {' ',
                                '\n',
                                '\t',
                                '-',
                                '+',
                                '.',
                                'e',
                                '0',
                                '9',
                                '#',
                                '<',
                                '>',
                                '"',
                                '=',
                                '\0',
                                '\xff'};

  /** Offsets of the runs of digits of @p text. */
  std::vector<std::pair<std::size_t, std::size_t>>
  number_runs(const std::string &text)
  {
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    for (std::size_t i = 0; i < text.size();)
    {
      if (std::isdigit(static_cast<unsigned char>(text[i])))
      {
        std::size_t j = i;
        while (j < text.size()
               && (std::isdigit(static_cast<unsigned char>(text[j]))
                   || text[j] == '.'))
          ++j;
        runs.emplace_back(i, j - i);
        i = j;
      }
      else
        ++i;
    }
    return runs;
  }

  /** One mutation of @p text. */
  void
  mutate_once(std::string &text, Random &random)
  {
    if (text.empty())
    {
      text.push_back(special_bytes[random.below(sizeof(special_bytes))]);
      return;
    }
    const std::size_t at = random.below(text.size());
    switch (random.below(8))
    {
      case 0:
        text[at] ^= static_cast<char>(1u << random.below(8));
        break;
      case 1:
        text[at] = special_bytes[random.below(sizeof(special_bytes))];
        break;
      case 2:
        text.erase(at, 1 + random.below(16));
        break;
      case 3:
        text.insert(at, text.substr(at, 1 + random.below(64)));
        break;
      case 4:
        text.resize(at);
        break;
      case 5:
      {
        const auto runs = number_runs(text);
        if (runs.empty())
          break;
        const auto [start, length] = runs[random.below(runs.size())];
        text.replace(start,
                     length,
                     extreme_numbers[random.below(std::size(extreme_numbers))]);
        break;
      }
      case 6:
      {
        // A binary count or index overwritten by an extreme integer.
        const std::uint32_t words[]
          = {0xffffffffu, 0x7fffffffu, 0x80000000u, 0x00010000u, 0u, 3u};
        const std::uint32_t w = words[random.below(std::size(words))];
        const std::size_t   n = std::min<std::size_t>(4, text.size() - at);
        std::memcpy(&text[at], &w, n);
        break;
      }
      default:
      {
        // Two lines swapped (a header line moved after the data).
        std::vector<std::string> lines;
        std::istringstream       in(text);
        for (std::string l; std::getline(in, l);)
          lines.push_back(l);
        if (lines.size() < 2)
          break;
        std::swap(lines[random.below(lines.size())],
                  lines[random.below(lines.size())]);
        text.clear();
        for (const auto &l : lines)
          text += l + "\n";
        break;
      }
    }
  }

  /** Thrown when an accepted input gives an inconsistent result. */
  struct Inconsistent : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  template <typename Points>
  void
  check_finite(const Points &points)
  {
    for (const auto &p : points)
      for (unsigned int d = 0; d < 3; ++d)
        if (!std::isfinite(p[d]))
          throw Inconsistent("a vertex with a coordinate that is not finite");
  }

  template <typename Cells>
  void
  check_indices(const Cells &cells, const std::size_t n_vertices)
  {
    for (const auto &c : cells)
      for (const unsigned int v : c)
        if (v >= n_vertices)
          throw Inconsistent("a cell with vertex " + std::to_string(v) + " of "
                             + std::to_string(n_vertices));
  }

  void
  read_as_surface(const std::string &file)
  {
    const SurfaceMesh surface = read_surface(file);
    check_finite(surface.vertices);
    check_indices(surface.triangles, surface.vertices.size());
    check_closed_surface(surface, file, SurfaceRepairOptions());
  }

  void
  read_as_volume(const std::string &file)
  {
    TetMesh mesh = read_tet_mesh(file);
    check_finite(mesh.vertices);
    check_indices(mesh.tetrahedra, mesh.vertices.size());
    orient_tetrahedra(mesh, file);
    remove_pinched_tetrahedra(mesh);
    std::vector<Point<3>>    vertices;
    std::vector<CellData<3>> cells;
    split_into_hexahedra(mesh, vertices, cells);
    check_finite(vertices);
  }

  void
  read_as_vertex_data(const std::string &file)
  {
    const VertexScalars data = read_vertex_data(file);
    if (data.empty())
      throw Inconsistent("no per-vertex field and no error");
  }

  void
  read_as_landmarks(const std::string &file)
  {
    const unsigned int n = 1000;
    check_indices(read_landmark_file(file, n), n);
  }

  template <int dim>
  void
  set_up_stage(const ProblemParameters &parameters,
               ParameterHandler        &prm,
               const std::string       &work)
  {
    // Rethrown once the simulator (with its timer) is gone, as sulcus does.
    std::exception_ptr error;
    {
      std::ostringstream screen;
      Simulator<dim>     simulator(parameters, prm, work + "/run", screen);
      try
      {
        simulator.rethrow_setup_error();
      }
      catch (const InputError &)
      {
        error = std::current_exception();
      }
    }
    if (error)
      std::rethrow_exception(error);
  }

  /** The parameter path; an InputError is located by the reader. */
  void
  read_as_parameters(const std::string &file, const std::string &work)
  {
    ParameterHandler prm;
    ProblemParameters::declare_parameters(prm);
    ParameterReader reader(prm);
    ProblemParameters::declare_moved_parameters(reader);
    try
    {
      reader.read_file(file);
      ProblemParameters parameters;
      parameters.parse_parameters(prm);
      if (parameters.dimension == 2)
        set_up_stage<2>(parameters, prm, work);
      else
        set_up_stage<3>(parameters, prm, work);
    }
    catch (const InputError &e)
    {
      throw reader.locate(e);
    }
  }

  /** What happened to the mutants of one format. */
  struct Tally
  {
    unsigned int seeds    = 0;
    unsigned int inputs   = 0;
    unsigned int accepted = 0;
    unsigned int rejected = 0;
    unsigned int findings = 0;
    double       seconds  = 0.;
    double       slowest  = 0.;
  };

  /** The mutant being read, for the hang alarm. */
  std::string current_input;

  extern "C" void
  on_alarm(int)
  {
    const char message[]       = "sulcus-fuzz: hang (more than 20 s) reading ";
    [[maybe_unused]] ssize_t n = write(2, message, sizeof(message) - 1);
    n = write(2, current_input.c_str(), current_input.size());
    n = write(2, "\n", 1);
    _exit(4);
  }

  struct Options
  {
    unsigned int  mutations = 100;
    std::uint64_t seed      = 1;
    bool          timing    = false;
    bool          verbose   = false;
    std::string   work      = "fuzz-work";
    std::string   seeds;
  };

  Options
  parse_options(const int argc, char **argv)
  {
    Options o;
    for (int i = 1; i < argc; ++i)
    {
      const std::string a        = argv[i];
      const auto        value_of = [&]() -> std::string
      {
        if (i + 1 >= argc)
          throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--mutations")
        o.mutations = std::stoul(value_of());
      else if (a == "--seed")
        o.seed = std::stoull(value_of());
      else if (a == "--timing")
        o.timing = true;
      else if (a == "--verbose")
        o.verbose = true;
      else if (a == "--work")
        o.work = value_of();
      else if (o.seeds.empty() && !a.empty() && a[0] != '-')
        o.seeds = a;
      else
        throw std::runtime_error("unknown argument '" + a + "'");
    }
    if (o.seeds.empty())
      throw std::runtime_error(
        "usage: sulcus-fuzz [--mutations N] [--seed S] [--timing] "
        "[--verbose] [--work DIR] SEEDS.txt");
    return o;
  }

  std::string
  read_bytes(const std::string &file)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw std::runtime_error("cannot read seed " + file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  /** One finding: print it and keep its input. */
  void
  report_finding(const Options     &o,
                 const std::string &format,
                 const std::string &input,
                 const unsigned int index,
                 const std::string &what)
  {
    fs::create_directories(o.work + "/findings");
    const std::string kept = o.work + "/findings/" + format + "-"
                             + std::to_string(index) + "-"
                             + fs::path(input).filename().string();
    fs::copy_file(input, kept, fs::copy_options::overwrite_existing);
    std::cout << "finding: " << format << " mutant " << index << " (" << kept
              << "): " << what << std::endl;
  }

  /** Whether @p e is one line that names @p file. */
  bool
  clear_error(const InputError &e, const std::string &file)
  {
    const std::string line = e.located_message();
    return !e.message().empty() && line.find('\n') == std::string::npos
           && line.find(fs::path(file).filename().string())
                != std::string::npos;
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  Options                                  o;
  try
  {
    o = parse_options(argc, argv);
  }
  catch (const std::exception &e)
  {
    std::cerr << "sulcus-fuzz: " << e.what() << std::endl;
    return 2;
  }
  std::signal(SIGALRM, on_alarm);

  const std::map<std::string, std::function<void(const std::string &)>> paths{
    {"surface", read_as_surface},
    {"volume", read_as_volume},
    {"vertex-data", read_as_vertex_data},
    {"landmarks", read_as_landmarks},
    {"parameters",
     [&](const std::string &file) { read_as_parameters(file, o.work); }}};

  std::map<std::string, Tally> tallies;
  std::vector<std::string>     order;
  std::ifstream                seeds(o.seeds);
  if (!seeds)
  {
    std::cerr << "sulcus-fuzz: cannot read " << o.seeds << std::endl;
    return 2;
  }
  const fs::path root = fs::path(o.seeds).parent_path();
  std::string    line;
  unsigned int   seed_index = 0;
  while (std::getline(seeds, line))
  {
    std::istringstream in(line.substr(0, line.find('#')));
    std::string        label, format, file;
    if (!(in >> format >> file))
      continue;
    label          = format + " " + fs::path(file).filename().string();
    const auto how = paths.find(format);
    if (how == paths.end())
    {
      std::cerr << "sulcus-fuzz: " << o.seeds << ": unknown format '" << format
                << "'" << std::endl;
      return 2;
    }
    if (!tallies.count(label))
      order.push_back(label);
    Tally &tally = tallies[label];
    ++tally.seeds;

    const std::string original = read_bytes((root / file).string());
    const fs::path    dir      = fs::path(o.work) / format;
    fs::create_directories(dir);
    const std::string input = (dir / fs::path(file).filename()).string();
    Random            random(o.seed * 1000003u + seed_index++);
    for (unsigned int m = 0; m < o.mutations; ++m)
    {
      std::string text = original;
      for (std::size_t k = 1 + random.below(4); k > 0; --k)
        mutate_once(text, random);
      std::ofstream(input, std::ios::binary) << text;
      current_input = input;
      ++tally.inputs;

      const auto start = std::chrono::steady_clock::now();
      alarm(20);
      try
      {
        how->second(input);
        ++tally.accepted;
        if (o.verbose)
          std::cout << "accepted: " << input << std::endl;
      }
      catch (const InputError &e)
      {
        ++tally.rejected;
        if (o.verbose)
          std::cout << "rejected: " << e.located_message() << std::endl;
        if (!clear_error(e, input))
        {
          ++tally.findings;
          report_finding(
            o, format, input, m, "unclear error: " + e.located_message());
        }
      }
      catch (const Inconsistent &e)
      {
        ++tally.findings;
        report_finding(
          o, format, input, m, std::string("accepted, but ") + e.what());
      }
      catch (const std::exception &e)
      {
        ++tally.findings;
        report_finding(o,
                       format,
                       input,
                       m,
                       std::string("exception other than InputError: ")
                         + e.what());
      }
      alarm(0);
      const double s = std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - start)
                         .count();
      tally.seconds += s;
      tally.slowest = std::max(tally.slowest, s);
    }
  }

  std::cout << "format,seeds,inputs,accepted,rejected,findings";
  if (o.timing)
    std::cout << ",mean_ms,slowest_ms";
  std::cout << std::endl;
  unsigned int findings = 0;
  for (const auto &label : order)
  {
    const Tally &t = tallies[label];
    std::cout << label << "," << t.seeds << "," << t.inputs << "," << t.accepted
              << "," << t.rejected << "," << t.findings;
    if (o.timing)
      std::cout << "," << std::setprecision(3) << 1e3 * t.seconds / t.inputs
                << "," << 1e3 * t.slowest;
    std::cout << std::endl;
    findings += t.findings;
  }
  return findings == 0 ? 0 : 1;
}
