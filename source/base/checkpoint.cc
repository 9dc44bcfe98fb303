#include <capsule/base/checkpoint.h>
#include <capsule/base/input_error.h>

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace Capsule
{
  namespace
  {
    /** Dataset names: "a:" + name for arrays, "t:" + name for texts. */
    constexpr const char *checksum_name = "checksum";
    constexpr const char *format_name   = "t:format";
    constexpr const char *format        = "CapsuleFT checkpoint 1";

    void
    check_name(const std::string &name)
    {
      if (name.empty() || name.find('/') != std::string::npos ||
          name.find('.') == 0)
        throw std::invalid_argument("invalid checkpoint entry name '" + name +
                                    "'");
    }

    void
    write_dataset(const hid_t        file,
                  const std::string &name,
                  const hid_t        type,
                  const void        *data,
                  const hsize_t      n)
    {
      const hsize_t dims[1] = {n};
      const hid_t   space   = H5Screate_simple(1, dims, nullptr);
      const hid_t   set     = H5Dcreate2(
        file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      const herr_t status =
        set < 0 ?
          -1 :
          (n == 0 ? 0 :
                    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data));
      if (set >= 0)
        H5Dclose(set);
      H5Sclose(space);
      if (status < 0)
        throw std::runtime_error("cannot write '" + name + "'");
    }

    /** The number of elements of dataset @p name, after reading them into
     * @p out (resized by @p resize). */
    template <typename Container>
    void
    read_dataset(const hid_t        file,
                 const std::string &name,
                 const hid_t        type,
                 Container         &out)
    {
      const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      if (set < 0)
        throw std::runtime_error("cannot open '" + name + "'");
      const hid_t    space = H5Dget_space(set);
      const hssize_t n     = H5Sget_simple_extent_npoints(space);
      H5Sclose(space);
      out.resize(n < 0 ? 0 : n);
      const herr_t status =
        n <= 0 ? (n < 0 ? -1 : 0) :
                 H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
      H5Dclose(set);
      if (status < 0)
        throw std::runtime_error("cannot read '" + name + "'");
    }

    herr_t
    collect_name(hid_t, const char *name, const H5L_info_t *, void *names)
    {
      static_cast<std::vector<std::string> *>(names)->push_back(name);
      return 0;
    }

    void
    fnv(std::uint64_t &hash, const void *data, const std::size_t bytes)
    {
      const auto *p = static_cast<const unsigned char *>(data);
      for (std::size_t i = 0; i < bytes; ++i)
        hash = (hash ^ p[i]) * 1099511628211ull;
    }
  } // namespace



  void
  Checkpoint::set(const std::string &name, const std::vector<double> &values)
  {
    set(name, values.data(), values.size());
  }



  void
  Checkpoint::set(const std::string &name,
                  const double      *values,
                  const std::size_t  n)
  {
    check_name(name);
    arrays[name].assign(values, values + n);
  }



  void
  Checkpoint::set_scalar(const std::string &name, const double value)
  {
    set(name, &value, 1);
  }



  void
  Checkpoint::set_text(const std::string &name, const std::string &text)
  {
    check_name(name);
    texts[name] = text;
  }



  const std::vector<double> &
  Checkpoint::get(const std::string &name) const
  {
    const auto it = arrays.find(name);
    if (it == arrays.end())
      throw std::runtime_error("the checkpoint has no entry '" + name + "'.");
    return it->second;
  }



  const std::vector<double> &
  Checkpoint::get(const std::string &name, const std::size_t n) const
  {
    const auto &values = get(name);
    if (values.size() != n)
      throw std::runtime_error("the checkpoint entry '" + name + "' has " +
                               std::to_string(values.size()) +
                               " values where this run has " +
                               std::to_string(n) + ".");
    return values;
  }



  double
  Checkpoint::get_scalar(const std::string &name) const
  {
    return get(name, 1)[0];
  }



  std::vector<std::string>
  Checkpoint::array_names() const
  {
    std::vector<std::string> names;
    for (const auto &entry : arrays)
      names.push_back(entry.first);
    return names;
  }



  const std::string &
  Checkpoint::get_text(const std::string &name) const
  {
    const auto it = texts.find(name);
    if (it == texts.end())
      throw std::runtime_error("the checkpoint has no entry '" + name + "'.");
    return it->second;
  }



  std::uint64_t
  Checkpoint::checksum() const
  {
    std::uint64_t hash = 14695981039346656037ull;
    for (const auto &[name, values] : arrays)
      {
        fnv(hash, name.data(), name.size());
        fnv(hash, values.data(), values.size() * sizeof(double));
      }
    for (const auto &[name, text] : texts)
      {
        fnv(hash, name.data(), name.size());
        fnv(hash, text.data(), text.size());
      }
    return hash;
  }



  void
  Checkpoint::write(const std::string &filename) const
  {
    const std::string temporary = filename + ".partial";
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file =
      H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
      throw std::runtime_error("cannot create the checkpoint " + temporary +
                               " (is the disk full or the folder read-only?)");
    try
      {
        for (const auto &[name, values] : arrays)
          write_dataset(
            file, "a:" + name, H5T_NATIVE_DOUBLE, values.data(), values.size());
        for (const auto &[name, text] : texts)
          write_dataset(
            file, "t:" + name, H5T_NATIVE_UCHAR, text.data(), text.size());
        write_dataset(
          file, format_name, H5T_NATIVE_UCHAR, format, std::strlen(format));
        const std::uint64_t sum = checksum();
        write_dataset(file, checksum_name, H5T_NATIVE_UINT64, &sum, 1);
      }
    catch (const std::runtime_error &e)
      {
        H5Fclose(file);
        std::filesystem::remove(temporary);
        throw std::runtime_error("cannot write the checkpoint " + temporary +
                                 ": " + e.what());
      }
    if (H5Fclose(file) < 0)
      {
        std::filesystem::remove(temporary);
        throw std::runtime_error("cannot close the checkpoint " + temporary);
      }
    // On disk before the rename, so that a crash of the machine cannot
    // leave a renamed but empty file in place of the previous checkpoint.
    const int descriptor = ::open(temporary.c_str(), O_RDONLY);
    if (descriptor >= 0)
      {
        ::fsync(descriptor);
        ::close(descriptor);
      }
    std::filesystem::rename(temporary, filename);
  }



  Checkpoint
  Checkpoint::read(const std::string &filename)
  {
    if (!std::filesystem::is_regular_file(filename))
      throw InputError("there is no checkpoint <" + filename + "> to resume.");
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(filename.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0)
      throw InputError("the checkpoint <" + filename +
                       "> is not a readable HDF5 file (truncated or "
                       "corrupted); it is not used.");
    Checkpoint checkpoint;
    try
      {
        std::vector<std::string> names;
        if (H5Literate(file,
                       H5_INDEX_NAME,
                       H5_ITER_NATIVE,
                       nullptr,
                       collect_name,
                       &names) < 0)
          throw std::runtime_error("cannot list the entries");
        std::vector<std::uint64_t> stored;
        std::string                tag;
        for (const auto &name : names)
          if (name == checksum_name)
            read_dataset(file, name, H5T_NATIVE_UINT64, stored);
          else if (name == format_name)
            read_dataset(file, name, H5T_NATIVE_UCHAR, tag);
          else if (name.rfind("a:", 0) == 0)
            read_dataset(file,
                         name,
                         H5T_NATIVE_DOUBLE,
                         checkpoint.arrays[name.substr(2)]);
          else if (name.rfind("t:", 0) == 0)
            read_dataset(file,
                         name,
                         H5T_NATIVE_UCHAR,
                         checkpoint.texts[name.substr(2)]);
          else
            throw std::runtime_error("unknown entry '" + name + "'");
        if (tag != format)
          throw std::runtime_error("it is not a CapsuleFT checkpoint");
        if (stored.size() != 1 || stored[0] != checkpoint.checksum())
          throw std::runtime_error("its checksum does not match its contents");
      }
    catch (const std::runtime_error &e)
      {
        H5Fclose(file);
        throw InputError("the checkpoint <" + filename +
                         "> cannot be used: " + e.what() + ".");
      }
    H5Fclose(file);
    checkpoint.read_from =
      std::filesystem::path(filename).parent_path().string();
    return checkpoint;
  }



  const std::string &
  Checkpoint::folder() const
  {
    return read_from;
  }
} // namespace Capsule
