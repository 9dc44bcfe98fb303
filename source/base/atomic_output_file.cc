#include <capsule/base/atomic_output_file.h>
#include <capsule/base/input_error.h>

#include <cstdio>
#include <filesystem>

namespace Capsule
{
  AtomicOutputFile::AtomicOutputFile(const std::string &filename)
    : final_name(filename)
    , temporary_name(filename + ".partial")
    , file(temporary_name)
  {
    if (!file)
      throw InputError("cannot write the file <" + filename +
                       ">: check that its folder exists and is writable.");
  }



  AtomicOutputFile::~AtomicOutputFile()
  {
    if (!committed)
      {
        file.close();
        std::remove(temporary_name.c_str());
      }
  }



  std::ostream &
  AtomicOutputFile::stream()
  {
    return file;
  }



  void
  AtomicOutputFile::commit()
  {
    file.close();
    if (!file)
      throw InputError("writing the file <" + final_name +
                       "> failed (disk full?); the previous version, if any, "
                       "is kept.");
    std::filesystem::rename(temporary_name, final_name);
    committed = true;
  }
} // namespace Capsule
