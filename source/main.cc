#include <deal.II/base/multithread_info.h>

#include <spatula/interrupt.h>
#include <spatula/parameters.h>
#include <spatula/peeling_problem.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  const char *usage =
    "usage: spatula [--set \"Subsection/Entry=value\"]... [--threads N] [--resume] SCENE.prm\n"
    "       spatula --print-parameters\n"
    "\n"
    "Runs one peeling scene. Every entry not in SCENE.prm keeps its default,\n"
    "the reference study (Gouravaraju, Sauer & Gautam 2021); --set overrides\n"
    "entries after the file is read. SIGINT (Ctrl-C) or SIGTERM stops after\n"
    "the current load step with complete outputs and a checkpoint; --resume\n"
    "goes on from the checkpoint in Output/Directory (written every\n"
    "Output/Checkpoint interval steps) with the same scene. Exit status:\n"
    "0 run complete, 1 the run failed numerically, 2 bad input, 3 interrupted.\n";
}

int main(int argc, char **argv)
{
  std::string              scene;
  std::vector<std::string> overrides;
  unsigned int             threads = 0;
  bool                     resume  = false;

  for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--print-parameters")
        {
          spatula::print_parameters(std::cout);
          return 0;
        }
      else if (arg == "--help" || arg == "-h")
        {
          std::cout << usage;
          return 0;
        }
      else if (arg == "--resume")
        resume = true;
      else if (arg == "--set" && i + 1 < argc)
        overrides.emplace_back(argv[++i]);
      else if (arg == "--threads" && i + 1 < argc)
        {
          const std::string n = argv[++i];
          if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos ||
              std::stoul(n) == 0)
            {
              std::cerr << "spatula: error: --threads '" << n
                        << "'; allowed: an integer >= 1\n";
              return 2;
            }
          threads = std::stoul(n);
        }
      else if (!arg.empty() && arg[0] == '-')
        {
          std::cerr << "spatula: error: unknown option '" << arg << "' (see spatula --help)\n";
          return 2;
        }
      else if (scene.empty())
        scene = arg;
      else
        {
          std::cerr << "spatula: error: more than one scene file ('" << scene << "', '"
                    << arg << "')\n";
          return 2;
        }
    }
  if (scene.empty())
    {
      std::cerr << "spatula: error: no scene file given (see spatula --help)\n";
      return 2;
    }

  spatula::AllParameters prm;
  try
    {
      prm = spatula::AllParameters::read(scene, overrides);
    }
  catch (const spatula::InputError &e)
    {
      std::cerr << "spatula: error: " << e.what() << std::endl;
      return 2;
    }

  // Found out now, not after the first load steps.
  {
    const std::string &dir = prm.output.directory;
    std::error_code    ec;
    std::filesystem::create_directories(dir, ec);
    bool writable = !ec && std::filesystem::is_directory(dir);
    if (writable)
      {
        const std::string probe = dir + "/.spatula-write-test";
        writable                = static_cast<bool>(std::ofstream(probe));
        std::error_code ignored;
        std::filesystem::remove(probe, ignored);
      }
    if (!writable)
      {
        std::cerr << "spatula: error: entry 'Output/Directory' = '" << dir
                  << "' cannot be written (" << (ec ? ec.message() : "permission denied")
                  << "); allowed: a directory that can be created and written\n";
        return 2;
      }
  }

  if (prm.loading.type == spatula::Parameters::LoadingType::III &&
      prm.loading.peeling_angle != prm.loading.shaft_angle)
    std::cout << "note: Loading/Type = III pulls along the shaft at "
              << prm.loading.shaft_angle << " deg; Loading/Peeling angle = "
              << prm.loading.peeling_angle << " is not used\n";

  if (threads > 0)
    dealii::MultithreadInfo::set_thread_limit(threads);

  try
    {
      spatula::interrupt::install();
      spatula::PeelingProblem<2> problem(prm);
      const auto                 summary = problem.run(resume);
      return summary.status == "failed"      ? 1 :
             summary.status == "interrupted" ? 3 :
                                               0;
    }
  catch (const spatula::InputError &e)
    {
      std::cerr << "spatula: error: " << e.what() << std::endl;
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "spatula: error: " << e.what() << std::endl;
      return 1;
    }
}
