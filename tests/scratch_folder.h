// A fresh temporary folder per test executable and rank count, so that a
// test and its mpirun twin (or two ctest runs) never write into the same
// place under ctest -j.
#ifndef capsule_tests_scratch_folder_h
#define capsule_tests_scratch_folder_h

#include <deal.II/base/mpi.h>

#include <unistd.h>

#include <filesystem>
#include <string>

namespace CapsuleTest
{
  /** The empty folder temp/capsule_@p name_np<ranks>_<root's pid>, created
   * on first use (collective: every rank gets the root's path). */
  inline std::string
  scratch_folder(const std::string &name)
  {
    const MPI_Comm     comm  = MPI_COMM_WORLD;
    const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const int pid = dealii::Utilities::MPI::broadcast(comm, int(getpid()), 0);
    const std::string folder =
      (std::filesystem::temp_directory_path() /
       ("capsule_" + name + "_np" + std::to_string(ranks) + "_" +
        std::to_string(pid)))
        .string();
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
      }
    MPI_Barrier(comm);
    return folder;
  }
} // namespace CapsuleTest

#endif
