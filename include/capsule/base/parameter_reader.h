#ifndef capsule_base_parameter_reader_h
#define capsule_base_parameter_reader_h

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <istream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace Capsule
{
  /**
   * Reads a deal.II parameter file into a ParameterHandler whose entries
   * were declared beforehand. deal.II's own exceptions carry a stack trace a
   * user does not need; this class turns every problem with the file (missing,
   * unreadable, unknown key, value outside its pattern) into one InputError
   * that names the file, the line, the key and what is allowed.
   */
  class ParameterReader
  {
  public:
    /** Parses @p filename into @p prm; throws InputError on any problem. */
    static void
    read(dealii::ParameterHandler &prm, const std::string &filename);

    /**
     * Builds the InputError text for an entry that passed its pattern but
     * violates a condition involving other entries or the file system.
     */
    static std::string
    entry_error(const std::string &section,
                const std::string &entry,
                const std::string &problem);

    /** Every entry of @p prm with its value, keyed "Subsection/Entry"
     * ("Entry" at the top level). */
    static std::map<std::string, std::string>
    entries(const dealii::ParameterHandler &prm);

    /** Ends the documentation of every entry a resumed run may change, so
     * that the entry says so where it is declared and entries_resumable()
     * finds it. */
    static const std::string resumable_note;

    /** The keys (as entries()) whose documentation holds
     * resumable_note. */
    static std::set<std::string>
    entries_resumable(const dealii::ParameterHandler &prm);

    /**
     * @p entries (as entries(), of this run or of a checkpoint, perhaps of
     * an earlier version) in the one form two runs with the same settings
     * share: an entry that moved (@p moved: old key -> new key) and is set
     * at its old place has its value at the new key and the old place
     * empty; an entry missing (a version that did not declare it) has the
     * value that version ran with, its default (@p defaults).
     */
    static std::map<std::string, std::string>
    canonical_entries(std::map<std::string, std::string>        entries,
                      const std::map<std::string, std::string> &moved,
                      const std::map<std::string, std::string> &defaults);

  private:
    /** Calls @p visit for each 'set' line of a parameter file with the
     * subsection path ("A/B"), key, value, line number and the text of
     * the comment lines right above it (its documentation in deal.II's
     * PRM format). */
    static void
    scan(std::istream                                   &input,
         const std::function<void(const std::string &,
                                  const std::string &,
                                  const std::string &,
                                  unsigned int,
                                  const std::string &)> &visit);

    /** Throws InputError naming both lines if one key is set twice in the
     * same subsection. */
    static void
    refuse_repeated_entries(std::istream &input, const std::string &filename);
  };
} // namespace Capsule

#endif
