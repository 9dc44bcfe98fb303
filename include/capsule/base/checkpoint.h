#ifndef capsule_base_checkpoint_h
#define capsule_base_checkpoint_h

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace Capsule
{
  /**
   * The state of a run as named arrays of doubles and named texts, written
   * to and read from one HDF5 file. Each class that owns state puts its
   * own entries in (save()) and takes them out (load()); this class only
   * stores them. write() goes to a temporary name and renames, so the
   * previous checkpoint stays complete until the new one is; a checksum
   * over every entry is stored with them and checked by read(), which
   * refuses a truncated or altered file rather than loading part of it.
   */
  class Checkpoint
  {
  public:
    /** Stores @p values under @p name (replacing an earlier entry). */
    void
    set(const std::string &name, const std::vector<double> &values);

    /** Stores @p n values from @p values under @p name. */
    void
    set(const std::string &name, const double *values, std::size_t n);

    /** Stores one number under @p name. */
    void
    set_scalar(const std::string &name, double value);

    /** Stores a text under @p name. */
    void
    set_text(const std::string &name, const std::string &text);

    /** The array @p name; throws std::runtime_error naming it if absent. */
    const std::vector<double> &
    get(const std::string &name) const;

    /** The array @p name, which must have @p n values (else throws). */
    const std::vector<double> &
    get(const std::string &name, std::size_t n) const;

    /** The single number @p name. */
    double
    get_scalar(const std::string &name) const;

    /** The names of every array, in order (to compare two checkpoints). */
    std::vector<std::string>
    array_names() const;

    /** The text @p name. */
    const std::string &
    get_text(const std::string &name) const;

    /** Writes every entry to @p filename (atomically, with the checksum);
     * throws std::runtime_error if the file cannot be written. */
    void
    write(const std::string &filename) const;

    /** Reads @p filename; throws InputError naming the file if it is
     * missing, not a checkpoint, truncated or fails its checksum. */
    static Checkpoint
    read(const std::string &filename);

    /** The folder read() found the file in ("" for a checkpoint built in
     * memory): files that entries name are relative to it, so that a run's
     * folder can move between its segments. */
    const std::string &
    folder() const;

  private:
    /** FNV-1a over the names and bytes of every entry, in name order. */
    std::uint64_t
    checksum() const;

    std::map<std::string, std::vector<double>> arrays;
    std::map<std::string, std::string>         texts;
    std::string                                read_from;
  };
} // namespace Capsule

#endif
