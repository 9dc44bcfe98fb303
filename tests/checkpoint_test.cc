// Checkpoint files: what is written is read back bit for bit; a missing,
// truncated, altered or foreign file is refused with an InputError naming
// it, never half-loaded; a failed write leaves the previous file intact.
#include <capsule/base/checkpoint.h>
#include <capsule/base/input_error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "scratch_folder.h"

using Capsule::Checkpoint;

namespace
{
  std::string
  scratch(const std::string &name)
  {
    static const std::string dir = CapsuleTest::scratch_folder("checkpoint");
    return dir + "/" + name;
  }

  Checkpoint
  example()
  {
    Checkpoint          c;
    std::vector<double> v(1000);
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = std::sin(0.37 * i) * std::pow(10., int(i % 40) - 20);
    v[3] = std::numeric_limits<double>::denorm_min();
    c.set("fluid.velocity_0", v);
    c.set_scalar("fluid.time", 0.1 + 0.2);
    c.set("empty", std::vector<double>());
    c.set_text("run.parameters", "Fluid/Cells = 32, 32, 16\nLog every = 5\n");
    return c;
  }

  std::string
  read_error(const std::string &file)
  {
    try
      {
        Checkpoint::read(file);
      }
    catch (const Capsule::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(Checkpoint, ReadsBackBitForBit)
{
  const std::string file = scratch("roundtrip.h5");
  example().write(file);
  EXPECT_FALSE(std::filesystem::exists(file + ".partial"));
  const Checkpoint back = Checkpoint::read(file);
  const Checkpoint ref  = example();
  EXPECT_EQ(back.array_names(), ref.array_names());
  EXPECT_EQ(back.get("fluid.velocity_0"), ref.get("fluid.velocity_0"));
  EXPECT_EQ(back.get_scalar("fluid.time"), 0.1 + 0.2);
  EXPECT_TRUE(back.get("empty").empty());
  EXPECT_EQ(back.get_text("run.parameters"), ref.get_text("run.parameters"));
  EXPECT_THROW(back.get("fluid.velocity_0", 999), std::runtime_error);
  EXPECT_THROW(back.get("absent"), std::runtime_error);
}

TEST(Checkpoint, TruncatedOrAlteredFilesAreRefused)
{
  const std::string file = scratch("good.h5");
  example().write(file);
  std::ifstream     in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)),
                          std::istreambuf_iterator<char>());
  const std::size_t n = bytes.size();
  ASSERT_GT(n, 8000u);

  // Cut at several lengths: each is refused, none loads.
  for (const double fraction : {0.0, 0.1, 0.5, 0.9, 0.999})
    {
      const std::string cut = scratch("cut.h5");
      std::ofstream(cut, std::ios::binary)
        << bytes.substr(0, std::size_t(fraction * n));
      const std::string message = read_error(cut);
      EXPECT_NE(message.find(cut), std::string::npos)
        << fraction << ": " << message;
    }

  // One byte of the velocity data flipped: the checksum catches it. The
  // data of a double array are found by their first value's bytes.
  const double      first = example().get("fluid.velocity_0")[1];
  const std::string pattern(reinterpret_cast<const char *>(&first),
                            sizeof(double));
  const std::size_t at = bytes.find(pattern);
  ASSERT_NE(at, std::string::npos);
  std::string altered = bytes;
  altered[at + 3] ^= 0x10;
  const std::string bad = scratch("altered.h5");
  std::ofstream(bad, std::ios::binary) << altered;
  EXPECT_NE(read_error(bad).find("checksum"), std::string::npos)
    << read_error(bad);

  EXPECT_NE(read_error(scratch("missing.h5")).find("no checkpoint"),
            std::string::npos);
  const std::string text = scratch("text.h5");
  std::ofstream(text) << "not a checkpoint\n";
  EXPECT_NE(read_error(text).find("not a readable HDF5 file"),
            std::string::npos);
}

TEST(Checkpoint, FailedWriteKeepsThePreviousFile)
{
  const std::string dir = scratch("readonly");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/checkpoint.h5";
  example().write(file);
  // A directory in the way of the temporary file makes the write fail
  // (permissions would not stop root, who runs the tests here).
  std::filesystem::create_directories(file + ".partial");
  Checkpoint newer = example();
  newer.set_scalar("fluid.time", 7.);
  EXPECT_THROW(newer.write(file), std::runtime_error);
  EXPECT_EQ(Checkpoint::read(file).get_scalar("fluid.time"), 0.1 + 0.2);
  std::filesystem::remove_all(file + ".partial");
  newer.write(file);
  EXPECT_EQ(Checkpoint::read(file).get_scalar("fluid.time"), 7.);
}
