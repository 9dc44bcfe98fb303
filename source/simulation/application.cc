#include <capsule/base/atomic_output_file.h>
#include <capsule/base/checkpoint.h>
#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>
#include <capsule/simulation/application.h>
#include <capsule/simulation/fluid_run.h>
#include <capsule/simulation/front_tracking_simulation.h>
#include <capsule/simulation/membrane_demo.h>
#include <capsule/simulation/membrane_stretch.h>
#include <capsule/simulation/run_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace Capsule
{
  namespace
  {
    const char *usage =
      "Usage:\n"
      "  capsule-ft [OPTIONS] FILE.prm      run the case in FILE.prm\n"
      "  capsule-ft --print-parameters [F]  write a complete, documented\n"
      "                                     default parameter file to F\n"
      "                                     (or to the screen)\n"
      "  capsule-ft --help                  this text\n"
      "Options:\n"
      "  --steps N      run only N time steps (the first N, or N more with\n"
      "                 --resume): a quick check of a case file\n"
      "  --resume       continue the run of FILE.prm from the checkpoint in\n"
      "                 its output folder (to a larger End time, too)\n"
      "  --overwrite    replace the results of an earlier run in the output\n"
      "                 folder (without it such a folder is refused)\n"
      "\n"
      "CapsuleFT simulates elastic capsules in viscous flow by front\n"
      "tracking (Li & Sarkar 2008). Examples are in prm/; every parameter\n"
      "is documented in the output of --print-parameters. Under MPI:\n"
      "  mpirun -np 2 capsule-ft FILE.prm\n"
      "Exit codes: 0 done, 1 the run failed (unstable, a solve diverged),\n"
      "2 bad input, 3 stopped by SIGINT/SIGTERM (resume with --resume).\n";

    /** Files by which a folder holds an earlier run's results. */
    const std::vector<std::string> result_files = {"parameters.prm",
                                                   "summary.txt",
                                                   "capsule.csv",
                                                   "checkpoint.h5",
                                                   "fluid.csv",
                                                   "deformation.csv",
                                                   "membrane.pvd"};

    /** Whether @p name is @p prefix, a number (digits, and dots between
     * the counter and rank of a PVTU piece) and @p suffix. */
    bool
    is_numbered(const std::string &name,
                const std::string &prefix,
                const std::string &suffix)
    {
      return name.size() > prefix.size() + suffix.size() &&
             name.compare(0, prefix.size(), prefix) == 0 &&
             name.compare(name.size() - suffix.size(), suffix.size(), suffix) ==
               0 &&
             std::isdigit(name[prefix.size()]) &&
             std::all_of(name.begin() + prefix.size(),
                         name.end() - suffix.size(),
                         [](const char c) {
                           return std::isdigit(c) || c == '.';
                         });
    }



    /** A file a run writes: one of #result_files, the fluid output, the
     * plot, a numbered snapshot (membrane_NNNN.vtu, fluid_NNNN.h5, on the
     * adaptive mesh fluid_NNNN.pvtu and its pieces fluid_NNNN.R.vtu), or
     * the adaptive mesh's checkpoint files (checkpoint_mesh_STEP...). */
    bool
    is_result_file(const std::string &name)
    {
      if (std::find(result_files.begin(), result_files.end(), name) !=
            result_files.end() ||
          name == "fluid.xdmf" || name == "fluid.pvd" ||
          name == "capsule.png" || name == "profile.csv")
        return true;
      for (const std::string prefix : {"membrane_", "fluid_"})
        for (const std::string suffix : {".vtu", ".pvtu", ".h5"})
          if (is_numbered(name, prefix, suffix))
            return true;
      for (const std::string suffix :
           {"", ".info", "_fixed.data", "_variable.data"})
        if (is_numbered(name, "checkpoint_mesh_", suffix))
          return true;
      return false;
    }



    void
    print_defaults(std::ostream &out)
    {
      dealii::ParameterHandler prm;
      RunParameters            defaults;
      defaults.add_parameters(prm);
      out << "# CapsuleFT parameter file with every entry at its default.\n"
          << "# Written by 'capsule-ft --print-parameters'.\n";
      prm.print_parameters(out, dealii::ParameterHandler::PRM);
    }


    /** The root's exclusive lock on an output folder (flock(2) on its
     * .capsule-ft.lock), held while the run lasts: two runs writing into
     * one folder would overwrite each other's checkpoint, and the ranks of
     * an mpirun killed by SIGKILL outlive it for seconds. The kernel
     * releases the lock however the process ends. */
    struct FolderLock
    {
      int descriptor = -1;
      /** The lock file if this run made it: a refused run removes it, so
       * that a folder the user already had is left as it was. */
      std::filesystem::path created;

      ~FolderLock()
      {
        if (descriptor >= 0)
          ::close(descriptor);
      }
    };



    /** What the command line asks for a run. */
    struct Command
    {
      std::string  filename;
      unsigned int max_steps = 0;
      bool         resume = false, overwrite = false;
    };



    /** --help and --print-parameters, which need no parameter file: the
     * exit code, or nothing for a run. */
    std::optional<int>
    answer_without_a_run(const int     argc,
                         char        **argv,
                         std::ostream &out,
                         std::ostream &err,
                         const bool    root)
    {
      const std::string first = argc > 1 ? argv[1] : "";
      if (argc < 2 || first == "--help" || first == "-h")
        {
          if (root)
            (argc < 2 ? err : out) << usage;
          return argc < 2 ? 2 : 0;
        }
      if (first != "--print-parameters")
        return std::nullopt;
      if (argc > 3)
        throw InputError("--print-parameters takes at most one file "
                         "name.\n" +
                         std::string(usage));
      if (!root)
        return 0;
      if (argc == 3)
        {
          AtomicOutputFile file(argv[2]);
          print_defaults(file.stream());
          file.commit();
          out << "Wrote the default parameters to " << argv[2] << "\n";
        }
      else
        print_defaults(out);
      return 0;
    }



    Command
    parse_command(const int argc, char **argv)
    {
      Command command;
      for (int a = 1; a < argc; ++a)
        {
          const std::string arg = argv[a];
          if (arg == "--resume")
            command.resume = true;
          else if (arg == "--overwrite")
            command.overwrite = true;
          else if (arg == "--steps")
            {
              const std::string n = a + 1 < argc ? argv[++a] : "";
              if (n.empty() ||
                  n.find_first_not_of("0123456789") != std::string::npos ||
                  n.size() > 9 || std::stoul(n) == 0)
                throw InputError("--steps takes a positive number of "
                                 "steps and a parameter file.\n" +
                                 std::string(usage));
              command.max_steps = std::stoul(n);
            }
          else if (arg.rfind("-", 0) == 0 || !command.filename.empty())
            throw InputError("unknown option or extra argument <" + arg +
                             ">.\n" + usage);
          else
            command.filename = arg;
        }
      if (command.filename.empty())
        throw InputError("no parameter file given.\n" + std::string(usage));
      if (command.resume && command.overwrite)
        throw InputError("--resume continues the results in the output "
                         "folder and --overwrite replaces them: give one.");
      return command;
    }



    /** The file of @p command read into @p parameters (declared in @p prm)
     * and checked; the notes of moved entries on @p out. */
    void
    read_parameters(const Command            &command,
                    dealii::ParameterHandler &prm,
                    RunParameters            &parameters,
                    std::ostream             &out,
                    const bool                root)
    {
      parameters.add_parameters(prm);
      parameters.default_entries = ParameterReader::entries(prm);
      ParameterReader::read(prm, command.filename);
      // A capsule list is found beside its parameter file, wherever the
      // run starts.
      std::string &list = parameters.capsules.capsule_list;
      if (!list.empty() && std::filesystem::path(list).is_relative())
        list = (std::filesystem::path(command.filename).parent_path() / list)
                 .lexically_normal()
                 .string();
      parameters.check();
      parameters.entries =
        ParameterReader::canonical_entries(ParameterReader::entries(prm),
                                           parameters.fluid.moved_keys,
                                           {});
      parameters.resumable_entries = ParameterReader::entries_resumable(prm);
      if (root)
        for (const std::string &note : parameters.fluid.moved_entries)
          out << "Note: " << note << "\n";
      if (command.resume && parameters.problem != ProblemType::capsule_in_flow)
        throw InputError("--resume continues a 'capsule in flow' run; <" +
                         command.filename +
                         "> has Problem = " + parameters.problem.name() + ".");
    }



    /** The output folder, refused if it holds an earlier run that
     * @p command neither resumes nor overwrites, created if missing (then
     * named in @p created_folder), refused while another run holds its
     * @p lock, cleared of killed writes on a resume and of the earlier
     * checkpoint on --overwrite. */
    void
    prepare_output_folder(const Command         &command,
                          const RunParameters   &parameters,
                          const bool             root,
                          std::filesystem::path &created_folder,
                          FolderLock            &lock)
    {
      const std::filesystem::path folder(parameters.output_folder);
      if (!command.resume && !command.overwrite)
        {
          std::string found;
          for (const auto &name : result_files)
            if (std::filesystem::exists(folder / name))
              found += (found.empty() ? "" : ", ") + name;
          if (!found.empty())
            throw InputError(ParameterReader::entry_error(
              "(top level)",
              "Output folder",
              "the folder <" + parameters.output_folder +
                "> holds the results of an earlier run (" + found +
                "). Choose another folder, continue that run with "
                "'capsule-ft --resume " +
                command.filename + "', or replace it with --overwrite."));
        }
      std::error_code ec;
      if (!std::filesystem::exists(folder))
        created_folder = folder;
      std::filesystem::create_directories(folder, ec);
      if (ec || !std::filesystem::is_directory(folder))
        throw InputError(
          ParameterReader::entry_error("(top level)",
                                       "Output folder",
                                       "cannot create the folder <" +
                                         parameters.output_folder +
                                         ">: " + ec.message() + "."));
      if (root)
        {
          const std::filesystem::path file    = folder / ".capsule-ft.lock";
          const bool                  existed = std::filesystem::exists(file);
          lock.descriptor =
            ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
          if (lock.descriptor >= 0 &&
              ::flock(lock.descriptor, LOCK_EX | LOCK_NB) != 0)
            {
              ::close(lock.descriptor);
              lock.descriptor = -2;
            }
          else if (lock.descriptor >= 0 && !existed)
            lock.created = file;
        }
      // Collective, so that every rank stops; a folder that cannot hold a
      // lock file (-1) fails at its first write with its own message.
      if (dealii::Utilities::MPI::min(root ? lock.descriptor : 0,
                                      MPI_COMM_WORLD) == -2)
        throw InputError(ParameterReader::entry_error(
          "(top level)",
          "Output folder",
          "another run is writing into the folder <" +
            parameters.output_folder +
            "> (it holds the lock .capsule-ft.lock there; after a killed "
            "mpirun its ranks may run on for a few seconds). Wait for it to "
            "end, or choose another folder."));
      // Left by a write that was killed: never a complete file.
      if (command.resume && root)
        for (const auto &file : std::filesystem::directory_iterator(folder))
          if (file.path().extension() == ".partial")
            std::filesystem::remove(file.path(), ec);
      // An earlier run's checkpoint must not be resumed into this one.
      if (command.overwrite && root)
        std::filesystem::remove(folder / "checkpoint.h5", ec);
    }



    /** The capsule run of @p parameters, resumed from the folder's
     * checkpoint if @p command asks, its end time shortened by --steps;
     * null if a resumed run has reached its end time already (said on
     * @p out). Everything is checked before the folder is touched. */
    std::unique_ptr<FrontTrackingSimulation>
    build_simulation(const Command &command,
                     RunParameters &parameters,
                     std::ostream  &out,
                     const bool     root)
    {
      const std::filesystem::path folder(parameters.output_folder);
      const Checkpoint            checkpoint =
        command.resume ? Checkpoint::read((folder / "checkpoint.h5").string()) :
                                    Checkpoint();
      // --steps shortens the run before the simulation is built from the
      // parameters (from the checkpoint's time on a resume).
      if (command.max_steps > 0)
        parameters.fluid.end_time =
          std::min(parameters.fluid.end_time,
                   (command.resume ? checkpoint.get_scalar("fluid.time") : 0.) +
                     command.max_steps * parameters.fluid.time_step);
      auto simulation = std::make_unique<FrontTrackingSimulation>(parameters);
      if (!command.resume)
        return simulation;
      // Refused here, the simulation is destroyed before the error
      // propagates (its timers would complain otherwise).
      std::string refused;
      try
        {
          simulation->resume(checkpoint);
        }
      catch (const std::exception &e)
        {
          refused = e.what();
        }
      if (!refused.empty())
        {
          simulation.reset();
          throw InputError(refused);
        }
      const double t  = simulation->fluid().time();
      const double dt = parameters.fluid.time_step;
      if (t >= parameters.fluid.end_time - 1e-9 * dt)
        {
          if (root)
            out << "The run in " << parameters.output_folder
                << " has reached its End time " << t
                << "; raise 'End time' to extend it.\n";
          return nullptr;
        }
      return simulation;
    }



    /** Once everything is checked: --overwrite removes the earlier run's
     * results, so that none of its files (a summary, numbered snapshots
     * beyond this run's last) outlives it in the folder; then the
     * parameters of this run, defaults filled in, go to parameters.prm. */
    void
    replace_earlier_results(const Command                  &command,
                            const RunParameters            &parameters,
                            const dealii::ParameterHandler &prm,
                            const bool                      root)
    {
      if (!root)
        return;
      const std::filesystem::path folder(parameters.output_folder);
      std::error_code             ec;
      if (command.overwrite)
        for (const auto &file : std::filesystem::directory_iterator(folder))
          if (is_result_file(file.path().filename().string()))
            std::filesystem::remove(file.path(), ec);
      AtomicOutputFile used(parameters.output_folder + "/parameters.prm");
      used.stream() << "# Parameters of this run, as read from "
                    << command.filename << " (defaults filled in).\n";
      prm.print_parameters(used.stream(), dealii::ParameterHandler::ShortPRM);
      used.commit();
    }



    /** The exit code of a run that ended as @p outcome (see usage). */
    int
    exit_code(const RunOutcome outcome)
    {
      switch (outcome)
        {
          case RunOutcome::finished:
            break;
          case RunOutcome::failed:
            return 1;
          case RunOutcome::interrupted:
            return 3;
        }
      return 0;
    }
  } // namespace



  int
  Application::run(int argc, char **argv, std::ostream &out, std::ostream &err)
  {
    const bool root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    // Bad input found after the output folder was made: the folder (or,
    // in a folder the user had, the lock file) goes again, so that a
    // refused run leaves nothing behind.
    std::filesystem::path created_folder;
    FolderLock            lock;
    try
      {
        if (const auto answered =
              answer_without_a_run(argc, argv, out, err, root))
          return *answered;
        const Command            command = parse_command(argc, argv);
        dealii::ParameterHandler prm;
        RunParameters            parameters;
        read_parameters(command, prm, parameters, out, root);
        prepare_output_folder(command, parameters, root, created_folder, lock);

        std::unique_ptr<FrontTrackingSimulation> simulation;
        if (parameters.problem == ProblemType::capsule_in_flow)
          {
            simulation = build_simulation(command, parameters, out, root);
            if (!simulation)
              return 0;
          }
        else if (command.max_steps > 0)
          parameters.fluid.end_time =
            std::min(parameters.fluid.end_time,
                     command.max_steps * parameters.fluid.time_step);
        replace_earlier_results(command, parameters, prm, root);

        std::ostringstream discard;
        std::ostream      &log = root ? out : discard;
        if (command.max_steps > 0)
          log << "--steps " << command.max_steps
              << ": the run ends at t = " << parameters.fluid.end_time << "\n";
        const RunOutcome outcome =
          simulation ? simulation->run(log) :
          parameters.problem == ProblemType::fluid_only ?
                       FluidRun(parameters).run(log) :
          parameters.problem == ProblemType::membrane_stretch ?
                       MembraneStretch(parameters).run(log) :
                       MembraneDemo(parameters).run(log);
        if (outcome == RunOutcome::interrupted)
          log << "Continue with: capsule-ft --resume " << command.filename
              << "\n";
        if (root)
          out << "\nResults are in " << parameters.output_folder << "/\n";
        return exit_code(outcome);
      }
    catch (const InputError &e)
      {
        if (root)
          err << "capsule-ft: error: " << e.what() << "\n";
        std::error_code ignored;
        if (root && !created_folder.empty())
          std::filesystem::remove_all(created_folder, ignored);
        else if (root && !lock.created.empty())
          std::filesystem::remove(lock.created, ignored);
        return 2;
      }
    catch (const std::exception &e)
      {
        if (root)
          err << "capsule-ft: the run failed: " << e.what() << "\n";
        return 1;
      }
  }
} // namespace Capsule
