// pfem: ./pfem input.prm [--resume | --restart | --check]
//                         [--set "Path/Entry=value"]...
//
// Reads Dimension (and the lengths of the lists of bodies and boundary
// conditions) in a first pass, declares every entry, parses the file
// strictly, and runs Simulator<2> or Simulator<3>. Any error in the input
// stops the run before any computation with the file, the line, the entry
// and the reason, and exit status 2; a failure during the run exits with 1.
// SIGTERM / SIGINT / SIGUSR1 / SIGUSR2 write a checkpoint and exit with 3
// (under mpirun: SIGUSR1, which mpirun forwards); --resume continues
// from the newest checkpoint in the output directory.
#include <pfem/core/input.h>
#include <pfem/core/step_module.h>
#include <pfem/core/version.h>
#include <pfem/io/checkpoint.h>
#include <pfem/simulator/overrides.h>
#include <pfem/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const char *usage =
    "usage: pfem [options] input.prm [--resume | --restart | --check] [--set "
    "\"Path/Entry=value\"]...\n"
    "\n"
    "Particle finite element method for tunnelling: elastic bodies whose\n"
    "mesh is rebuilt from the particles every step (CGAL Delaunay +\n"
    "alpha shape) and solved with deal.II simplex finite elements.\n"
    "\n"
    "options:\n"
    "  -h, --help                 this text\n"
    "  --version                  pfem's version and git commit, and the\n"
    "                             versions of the libraries it uses\n"
    "  --resume                   continue from the newest checkpoint in the\n"
    "                             output directory (subsection Checkpoint)\n"
    "  --restart                  start anew although the output directory\n"
    "                             holds the checkpoint of an unfinished run\n"
    "                             (moved aside with its files); without it\n"
    "                             such a run is refused\n"
    "  --print-parameters [N B C] every input entry with its documentation\n"
    "                             and default, for dimension N (2) with B\n"
    "                             bodies (1) and C boundary conditions (1)\n"
    "  --check                    set the model up and check it without\n"
    "                             running a step: the set-up errors and\n"
    "                             warnings, and the numbers they come from\n"
    "                             (spacings, rest distances, crack band,\n"
    "                             wave speed, suggested time step)\n"
    "  --set \"Path/Entry=value\"  set an entry over the file's value\n"
    "                             (repeatable; e.g. --set \"Time/End "
    "time=0.4\"\n"
    "                             --set \"Body 1/Material/Young's "
    "modulus=2e9\")\n"
    "\n"
    "Run in parallel with: mpirun -np 4 pfem input.prm\n"
    "Examples: prm/*.prm; reference: doc/parameters.md\n";

  /// deal.II's exception text carries a banner; keep the useful lines.
  std::string
    clean_message(const std::string &what)
  {
    std::istringstream in(what);
    std::string        line, result;
    bool               in_info = false;
    while (std::getline(in, line))
      {
        if (line.find("Additional information:") != std::string::npos)
          {
            in_info = true;
            continue;
          }
        if (in_info)
          {
            if (line.find("-----") != std::string::npos ||
                line.find("Stacktrace") != std::string::npos)
              break;
            const std::string t = dealii::Utilities::trim(line);
            if (!t.empty())
              result += (result.empty() ? "" : " ") + t;
          }
      }
    return result.empty() ? what : result;
  }

  template <int dim>
  int
    run(const MPI_Comm            comm,
        dealii::ParameterHandler &prm,
        const pfem::InputLayout  &layout,
        const std::string        &filename,
        const bool                resume,
        const bool                restart)
  {
    const std::string directory =
      std::filesystem::absolute(filename).parent_path().string();
    pfem::Simulator<dim> simulator(comm, prm, layout, directory, std::cout);
    simulator.setup();
    if (resume)
      simulator.resume_from_newest_checkpoint();
    if (restart)
      simulator.restart_over_unfinished_run();
    // a signal is only noted here; the time loop checkpoints and stops
    pfem::install_stop_signal_handlers();
    const auto summary = simulator.run();
    // 3: stopped by a signal with a checkpoint written (a job script can
    // requeue the run with --resume)
    return summary.interrupted ? 3 : 0;
  }
  /// --check: the model set up and checked, no step run, no file written.
  template <int dim>
  int
    check(const MPI_Comm            comm,
          dealii::ParameterHandler &prm,
          const pfem::InputLayout  &layout,
          const std::string        &filename)
  {
    const std::string directory =
      std::filesystem::absolute(filename).parent_path().string();
    pfem::Simulator<dim> simulator(comm, prm, layout, directory, std::cout);
    simulator.check();
    return 0;
  }

  /// --help: the usage and the registered step modules.
  int
    print_help(const bool root)
  {
    if (root)
      {
        std::cout << usage
                  << "\nStep modules (each runs where the input enables "
                     "it; doc/architecture.md):\n";
        std::size_t width = 0;
        for (const auto &module : pfem::registered_step_modules())
          width = std::max(width, module.name.size());
        for (const auto &module : pfem::registered_step_modules())
          std::cout << "  " << std::left << std::setw(int(width) + 2)
                    << module.name << module.description << "\n";
      }
    return 0;
  }

  /// --print-parameters [N B C]: every entry for that layout.
  int
    print_parameters(const bool root, const std::vector<std::string> &args)
  {
    using namespace dealii;
    pfem::InputLayout layout;
    // the counts as the input's entries allow them (Number of bodies
    // 1-64, Number of boundary conditions 0-64)
    int counts[3] = {2, 1, 1};
    try
      {
        for (unsigned int k = 1; k < args.size() && k <= 3; ++k)
          {
            std::size_t used = 0;
            counts[k - 1]    = std::stoi(args[k], &used);
            if (used != args[k].size())
              throw std::invalid_argument(args[k]);
          }
      }
    catch (const std::exception &)
      {
        if (root)
          std::cerr << "pfem: --print-parameters takes numbers\n";
        return 2;
      }
    if (counts[0] != 2 && counts[0] != 3)
      {
        if (root)
          std::cerr << "pfem: the dimension must be 2 or 3\n";
        return 2;
      }
    if (counts[1] < 1 || counts[1] > 64 || counts[2] < 0 || counts[2] > 64)
      {
        if (root)
          std::cerr << "pfem: --print-parameters N B C: the number of "
                       "bodies B must lie in 1-64 and the number of "
                       "boundary conditions C in 0-64\n";
        return 2;
      }
    layout.dimension    = counts[0];
    layout.n_bodies     = counts[1];
    layout.n_conditions = counts[2];
    ParameterHandler prm;
    pfem::declare_all_parameters(prm, layout);
    if (root)
      prm.print_parameters(std::cout, ParameterHandler::PRM);
    return 0;
  }

  /// What the file says before any entry is converted: an entry set twice
  /// (ParameterHandler would take the second silently), a number without a
  /// double value (1e-320, 1e400: refused here rather than where an entry
  /// is converted, far from the input). Returns the error line, or "".
  std::string
    check_input_text(const pfem::InputFile &input)
  {
    std::ostringstream error;
    const auto         twice = input.duplicate_entry();
    if (!twice.path.empty())
      error << "pfem: error in " << pfem::InputFile::describe(twice.second)
            << ": entry '" << twice.path << "' is set twice (also "
            << (twice.first.file == twice.second.file ?
                  "line " + std::to_string(twice.first.line) :
                  pfem::InputFile::describe(twice.first))
            << "); set each entry once\n";
    else
      {
        const auto bad = input.out_of_range_number();
        if (!bad.path.empty())
          error << "pfem: error in " << pfem::InputFile::describe(bad.where)
                << ": entry '" << bad.path << "': the number " << bad.number
                << " has no double-precision value (it lies outside "
                   "2.2e-308 ... 1.8e308 in magnitude, or is "
                   "denormal); write 0 or a representable number\n";
      }
    return error.str();
  }

  /// A listed body or boundary condition must be described: defaults would
  /// silently put a unit block into the model. Returns the error line, or
  /// "".
  std::string
    check_listed_subsections(const pfem::InputFile   &input,
                             const pfem::InputLayout &layout,
                             const std::string       &filename)
  {
    std::vector<std::string> required;
    for (unsigned int b = 1; b <= layout.n_bodies; ++b)
      required.push_back("Body " + std::to_string(b));
    for (unsigned int c = 1; c <= layout.n_conditions; ++c)
      required.push_back("Boundary condition " + std::to_string(c));
    for (const auto &name : required)
      if (input.subsection(name).line == 0)
        return "pfem: error in " + filename + ": subsection '" + name +
               "' is missing (the Number of ... entries ask for it)\n";
    return "";
  }

  /// A relative mesh file is found beside the file that names it: an
  /// included file's mesh beside that file, as its includes are.
  void
    resolve_mesh_files(const pfem::InputFile    &input,
                       const pfem::InputLayout  &layout,
                       const std::string        &filename,
                       dealii::ParameterHandler &prm)
  {
    for (unsigned int b = 1; b <= layout.n_bodies; ++b)
      {
        const std::string section = "Body " + std::to_string(b);
        const auto        where   = input.entry(section + "/Mesh file");
        prm.enter_subsection(section);
        const std::string mesh = prm.get("Mesh file");
        if (where.line > 0 && !mesh.empty() &&
            std::filesystem::path(mesh).is_relative() &&
            std::filesystem::absolute(where.file).parent_path() !=
              std::filesystem::absolute(filename).parent_path())
          prm.set("Mesh file",
                  (std::filesystem::absolute(where.file).parent_path() / mesh)
                    .lexically_normal()
                    .string());
        prm.leave_subsection();
      }
  }

  /// ParameterHandler says "Line <N> of file <F>: why" of the text with the
  /// includes expanded; say it our way, with the file and line the text
  /// came from. (No std::regex over the message: it holds the user's text,
  /// of any length, and libstdc++'s matcher recurses per character.)
  std::string
    parse_error_line(const std::string     &what,
                     const pfem::InputFile &input,
                     const std::string     &filename)
  {
    std::string message = clean_message(what);
    // an entry of tens of kB is quoted by its start
    constexpr std::size_t longest = 600;
    if (message.size() > longest)
      message = message.substr(0, longest) + "... (" +
                std::to_string(message.size()) + " characters)";
    const std::string head       = "Line <";
    const std::size_t number_end = message.rfind(head, 0) == 0 ?
                                     message.find('>', head.size()) :
                                     std::string::npos;
    const std::string file_part  = "> of file <";
    const std::size_t reason =
      (number_end != std::string::npos &&
       message.compare(number_end, file_part.size(), file_part) == 0) ?
        message.find(">: ", number_end + file_part.size()) :
        std::string::npos;
    const std::string number =
      number_end == std::string::npos ?
        std::string() :
        message.substr(head.size(), number_end - head.size());
    if (reason != std::string::npos && !number.empty() && number.size() < 10 &&
        number.find_first_not_of("0123456789") == std::string::npos)
      return "pfem: error in " +
             pfem::InputFile::describe(input.origin(std::stoul(number))) +
             ": " + message.substr(reason + 3) + "\n";
    return "pfem: error in " + filename + ": " + message + "\n";
  }
  /// What the command line asks for after the first-argument options.
  struct Arguments
  {
    bool                             resume  = false;
    bool                             restart = false;
    bool                             check   = false;
    std::vector<pfem::InputOverride> overrides;
    std::string                      filename;
  };

  /// --resume, --check and --set anywhere, one input file. Returns -1 when
  /// the run goes on, else the exit status (the message printed).
  int
    parse_arguments(std::vector<std::string> args,
                    const bool               root,
                    Arguments               &arguments)
  {
    for (auto a = args.begin(); a != args.end();)
      if (*a == "--resume" || *a == "--restart" || *a == "--check")
        {
          (*a == "--resume"  ? arguments.resume :
           *a == "--restart" ? arguments.restart :
                               arguments.check) = true;
          a                                     = args.erase(a);
        }
      else if (*a == "--set" || a->rfind("--set=", 0) == 0)
        {
          std::string text = a->substr(std::min<std::size_t>(a->size(), 6));
          if (*a == "--set")
            {
              a = args.erase(a);
              if (a == args.end())
                {
                  if (root)
                    std::cerr << "pfem: --set needs an argument "
                                 "\"Subsection/Entry=value\"\n";
                  return 2;
                }
              text = *a;
            }
          a = args.erase(a);
          try
            {
              arguments.overrides.push_back(pfem::parse_override(text));
            }
          catch (const pfem::OverrideError &e)
            {
              if (root)
                std::cerr << "pfem: error in " << e.what() << "\n";
              return 2;
            }
        }
      else
        ++a;
    if (args.empty() || args[0][0] == '-' || args.size() > 1)
      {
        if (root)
          std::cerr << "pfem: unknown option or extra argument\n" << usage;
        return 2;
      }
    if (int(arguments.resume) + int(arguments.restart) + int(arguments.check) >
        1)
      {
        if (root)
          std::cerr << "pfem: --resume, --restart and --check exclude each "
                       "other (--check runs no step)\n";
        return 2;
      }
    arguments.filename = args[0];
    return -1;
  }
} // namespace

int
  main(int argc, char **argv)
{
  using namespace dealii;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const bool root = Utilities::MPI::this_mpi_process(comm) == 0;

  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty())
    {
      if (root)
        std::cerr << usage;
      return 2;
    }
  if (args[0] == "-h" || args[0] == "--help")
    return print_help(root);
  if (args[0] == "--print-parameters")
    return print_parameters(root, args);
  if (args[0] == "--version")
    {
      if (root)
        std::cout << pfem::version_line() << "\n" << pfem::library_versions();
      return 0;
    }
  Arguments arguments;
  if (const int status = parse_arguments(args, root, arguments); status >= 0)
    return status;
  const bool         resume    = arguments.resume;
  const auto        &overrides = arguments.overrides;
  const std::string &filename  = arguments.filename;
  // Read the file and what it includes: a directory, a binary file, JSON,
  // an include cycle stop here with the file and line.
  std::unique_ptr<pfem::InputFile> input;
  try
    {
      input = std::make_unique<pfem::InputFile>(filename);
    }
  catch (const pfem::InputFileError &e)
    {
      if (root)
        {
          std::cerr << "pfem: ";
          if (e.origin.line > 0)
            std::cerr << "error in " << pfem::InputFile::describe(e.origin)
                      << ": ";
          std::cerr << e.what() << "\n";
        }
      return 2;
    }
  if (const std::string error = check_input_text(*input); !error.empty())
    {
      if (root)
        std::cerr << error;
      return 2;
    }

  pfem::InputLayout layout;
  ParameterHandler  prm;
  try
    {
      layout = pfem::read_input_layout(*input);
      pfem::declare_all_parameters(prm, layout);
      if (const std::string undeclared = pfem::undeclared_name(*input, prm);
          !undeclared.empty())
        {
          if (root)
            std::cerr << undeclared;
          return 2;
        }
      std::istringstream text(input->text());
      prm.parse_input(text, filename);
      const std::string missing =
        check_listed_subsections(*input, layout, filename);
      if (!missing.empty())
        {
          if (root)
            std::cerr << missing;
          return 2;
        }
      resolve_mesh_files(*input, layout, filename, prm);
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << parse_error_line(e.what(), *input, filename);
      return 2;
    }
  // the command line's entries over the file's (relative file names in
  // them, like the file's, are taken from the input's directory)
  try
    {
      pfem::apply_overrides(prm, overrides);
      // results/<input> by default: every input its own directory
      pfem::name_output_after(prm,
                              std::filesystem::path(filename).stem().string());
    }
  catch (const pfem::OverrideError &e)
    {
      if (root)
        std::cerr << "pfem: error in " << e.what() << "\n";
      return 2;
    }

  try
    {
      if (arguments.check)
        return layout.dimension == 2 ? check<2>(comm, prm, layout, filename) :
                                       check<3>(comm, prm, layout, filename);
      return layout.dimension == 2 ?
               run<2>(comm, prm, layout, filename, resume, arguments.restart) :
               run<3>(comm, prm, layout, filename, resume, arguments.restart);
    }
  catch (const pfem::InputError &e)
    {
      if (root)
        {
          const pfem::InputOrigin    where = input->entry(e.entry);
          const pfem::InputOverride *set =
            pfem::find_override(overrides, e.entry);
          std::cerr << "pfem: error in "
                    << (set != nullptr ? "--set '" + set->text + "'" :
                        where.line > 0 ? pfem::InputFile::describe(where) :
                                         filename)
                    << ": entry '" << e.entry << "'"
                    << (set == nullptr && where.line == 0 ? " (default value)" :
                                                            "")
                    << ": " << e.what() << "\n";
        }
      return 2;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "pfem: the run failed: " << clean_message(e.what())
                  << "\n";
      return 1;
    }
}
