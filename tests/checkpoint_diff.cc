/**
 * checkpoint_diff A B TOLERANCE: compares two checkpoints array by array
 * (the resume test's check that a resumed run reproduces the uninterrupted
 * one: fluid fields, node positions, integrator history, samples). Each
 * array's largest difference is taken relative to max(1, its largest
 * magnitude); the wall-clock entries, which differ between any two runs,
 * are skipped. Prints one line per array; exit 0 if every difference is
 * within TOLERANCE and both files hold the same arrays, 1 otherwise, 2 if a
 * file cannot be read (Checkpoint::read checks its checksum).
 */
#include <capsule/base/checkpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <set>
#include <string>

int
main(int argc, char **argv)
{
  if (argc != 4)
    {
      std::cerr << "usage: checkpoint_diff A.h5 B.h5 TOLERANCE\n";
      return 2;
    }
  const std::set<std::string> skipped = {"run.wall_time", "run.segment_steps"};
  try
    {
      const Capsule::Checkpoint a         = Capsule::Checkpoint::read(argv[1]);
      const Capsule::Checkpoint b         = Capsule::Checkpoint::read(argv[2]);
      const double              tolerance = std::atof(argv[3]);
      if (a.array_names() != b.array_names())
        {
          std::cout << "the checkpoints hold different arrays\n";
          return 1;
        }
      double worst = 0;
      for (const auto &name : a.array_names())
        {
          if (skipped.count(name) > 0)
            continue;
          const auto &x = a.get(name);
          const auto &y = b.get(name);
          if (x.size() != y.size())
            {
              std::cout << name << ": " << x.size() << " against " << y.size()
                        << " values\n";
              return 1;
            }
          double scale = 1, difference = 0;
          for (std::size_t i = 0; i < x.size(); ++i)
            {
              scale      = std::max(scale, std::abs(x[i]));
              difference = std::max(difference, std::abs(x[i] - y[i]));
            }
          if (!std::isfinite(difference))
            difference = HUGE_VAL;
          std::cout << name << ": " << x.size()
                    << " values, largest relative difference "
                    << difference / scale << "\n";
          worst = std::max(worst, difference / scale);
        }
      std::cout << "largest relative difference " << worst << " (tolerance "
                << tolerance << ")\n";
      return worst <= tolerance ? 0 : 1;
    }
  catch (const std::exception &e)
    {
      std::cout << e.what() << "\n";
      return 2;
    }
}
