// capsule-ft: reads a parameter file and runs it; see Application.
#include <capsule/simulation/application.h>

#include <deal.II/base/mpi.h>

#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return Capsule::Application::run(argc, argv, std::cout, std::cerr);
}
