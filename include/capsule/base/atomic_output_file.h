#ifndef capsule_base_atomic_output_file_h
#define capsule_base_atomic_output_file_h

#include <fstream>
#include <string>

namespace Capsule
{
  /**
   * An output file that appears under its final name only once it is
   * complete: the text goes to a temporary file beside it, and commit()
   * renames it into place. A run that dies half-way therefore never leaves a
   * half-written file, and an older complete file survives until its
   * replacement is ready.
   */
  class AtomicOutputFile
  {
  public:
    /** Opens a temporary file next to @p filename; throws InputError if the
     * folder cannot be written. */
    explicit AtomicOutputFile(const std::string &filename);

    /** Removes the temporary file if commit() was not reached. */
    ~AtomicOutputFile();

    AtomicOutputFile(const AtomicOutputFile &) = delete;
    AtomicOutputFile &
    operator=(const AtomicOutputFile &) = delete;

    /** The stream to write to. */
    std::ostream &
    stream();

    /** Flushes, closes and renames the file to its final name. */
    void
    commit();

  private:
    std::string   final_name;
    std::string   temporary_name;
    std::ofstream file;
    bool          committed = false;
  };
} // namespace Capsule

#endif
