#include <deal.II/base/multithread_info.h>

#include <spatula/interrupt.h>
#include <spatula/output_directory.h>
#include <spatula/parameters.h>
#include <spatula/peeling_problem.h>
#include <spatula/strings.h>
#include <spatula/version.h>

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace
{
  const char *usage =
    "usage: spatula [--set \"Subsection/Entry=value\"]... [--threads N] [--resume] SCENE.prm\n"
    "       spatula --print-parameters [prm|json] [--set ...] [SCENE.prm]\n"
    "       spatula --version\n"
    "\n"
    "Runs one peeling scene (a .prm or .json file). Every entry not in the\n"
    "scene keeps its default, the reference study (Gouravaraju, Sauer &\n"
    "Gautam 2021); --set overrides entries after the file is read.\n"
    "--print-parameters writes every entry with its value (the defaults, or\n"
    "the scene's with the --set applied) and documentation. SIGINT (Ctrl-C)\n"
    "or SIGTERM stops after the current load step with complete outputs and a\n"
    "checkpoint; --resume goes on from the checkpoint in Output/Directory\n"
    "(written every Output/Checkpoint interval steps) with the same scene and\n"
    "thread count. Exit status: 0 run complete, 1 the run failed (numerically,\n"
    "or an output could not be written), 2 bad input, 3 interrupted.\n";

  struct Options
  {
    std::string              scene;
    std::vector<std::string> overrides;
    unsigned int             threads = 0;
    bool                     resume  = false;
    /// --print-parameters and its format.
    std::optional<std::string> print;
    std::string                command_line;
  };

  /// An error of the command line or the input: one printable line, exit 2.
  int bad_input(const std::string &what)
  {
    std::cerr << "spatula: error: " << spatula::printable(what) << std::endl;
    return 2;
  }

  /// --threads N with N in [1, 1024].
  bool parse_threads(const std::string &n, unsigned int &threads)
  {
    if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || n.size() > 4)
      return false;
    const unsigned long value = std::strtoul(n.c_str(), nullptr, 10);
    threads                   = value;
    return value >= 1 && value <= 1024;
  }

  /// The options, or the exit status if there is nothing to run.
  std::optional<int> parse_arguments(const int argc, char **argv, Options &o)
  {
    for (int i = 0; i < argc; ++i)
      o.command_line += (i ? " " : "") + spatula::shell_quoted(argv[i]);
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h")
          {
            std::cout << usage;
            return 0;
          }
        else if (arg == "--version")
          {
            std::cout << spatula::version_line() << std::endl;
            return 0;
          }
        else if (arg == "--print-parameters")
          {
            o.print = "prm";
            if (i + 1 < argc && (std::string(argv[i + 1]) == "prm" ||
                                 std::string(argv[i + 1]) == "json"))
              o.print = argv[++i];
          }
        else if (arg == "--resume")
          o.resume = true;
        else if (arg == "--set" && i + 1 < argc)
          o.overrides.emplace_back(argv[++i]);
        else if (arg == "--threads" && i + 1 < argc)
          {
            const std::string n = argv[++i];
            if (!parse_threads(n, o.threads))
              return bad_input("--threads '" + n + "'; allowed: an integer in [1, 1024]");
          }
        else if (!arg.empty() && arg[0] == '-')
          return bad_input("unknown option '" + arg + "' (see spatula --help)");
        else if (o.scene.empty())
          o.scene = arg;
        else
          return bad_input("more than one scene file ('" + o.scene + "', '" + arg + "')");
      }
    if (o.scene.empty() && !o.print)
      return bad_input("no scene file given (see spatula --help)");
    return std::nullopt;
  }

  /// A signal has come during start-up: nothing of the run is left.
  int stopped_at_start(spatula::OutputDirectory *directory)
  {
    if (directory)
      directory->abandon();
    std::cerr << "spatula: stopped by signal " << spatula::interrupt::requested
              << " during start-up; nothing was written" << std::endl;
    return 3;
  }

  int run(const Options &o, spatula::AllParameters &prm)
  {
    using spatula::interrupt::requested;
    if (o.resume && !spatula::OutputDirectory::has_checkpoint(prm.output.directory))
      return bad_input("--resume: no checkpoint '" + prm.output.directory +
                       "/checkpoint.bin' (is Output/Checkpoint interval > 0 and did the run "
                       "get that far?); allowed: an output directory with a checkpoint");
    // The problem is made first: it refuses scenes whose initial state is
    // not finite before anything is written.
    spatula::PeelingProblem<2> problem(prm);
    if (requested)
      return stopped_at_start(nullptr);
    spatula::OutputDirectory directory(prm.output.directory, o.resume);
    if (requested)
      return stopped_at_start(&directory);
    if (!o.resume)
      directory.clear_outputs_and_write("parameters.prm", prm.prm_text);
    if (prm.loading.type == spatula::Parameters::LoadingType::III &&
        prm.loading.peeling_angle != prm.loading.shaft_angle &&
        prm.loading.peeling_angle != spatula::AllParameters::defaults().loading.peeling_angle)
      std::cout << "note: Loading/Type = III pulls along the shaft at "
                << prm.loading.shaft_angle << " deg; Loading/Peeling angle = "
                << prm.loading.peeling_angle << " is not used\n";
    if (requested)
      return stopped_at_start(o.resume ? nullptr : &directory);
    const auto summary = problem.run(o.resume);
    if (summary.status == "failed")
      std::cerr << "spatula: error: " << spatula::printable(summary.message) << std::endl;
    return summary.status == "failed"      ? 1 :
           summary.status == "interrupted" ? 3 :
                                             0;
  }
} // namespace

int main(int argc, char **argv)
{
  // Signals are honoured from here on: a stop during start-up exits 3.
  spatula::interrupt::install();
  Options o;
  if (const auto status = parse_arguments(argc, argv, o))
    return *status;
  try
    {
      if (o.print)
        {
          spatula::print_parameters(std::cout, o.scene, o.overrides, *o.print);
          return 0;
        }
      spatula::AllParameters prm = spatula::AllParameters::read(o.scene, o.overrides);
      prm.command_line           = o.command_line;
      if (spatula::interrupt::requested)
        return stopped_at_start(nullptr);
      if (o.threads > 0)
        dealii::MultithreadInfo::set_thread_limit(o.threads);
      return run(o, prm);
    }
  catch (const spatula::InputError &e)
    {
      return bad_input(e.what());
    }
  catch (const std::exception &e)
    {
      std::cerr << "spatula: error: " << spatula::printable(e.what()) << std::endl;
      return 1;
    }
}
