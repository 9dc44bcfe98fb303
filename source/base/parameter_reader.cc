#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace Capsule
{
  void
  ParameterReader::read(dealii::ParameterHandler &prm,
                        const std::string        &filename)
  {
    if (!std::filesystem::is_regular_file(filename))
      throw InputError("the parameter file <" + filename +
                       "> does not exist or is not a regular file. Write a "
                       "documented default one with "
                       "'capsule-ft --print-parameters " +
                       filename + "'.");
    std::ifstream input(filename);
    if (!input)
      throw InputError("the parameter file <" + filename +
                       "> cannot be opened for reading.");
    try
      {
        prm.parse_input(input, filename);
      }
    catch (const dealii::ExceptionBase &e)
      {
        // deal.II's text already names the file and line; fold its
        // indented layout into one line.
        std::ostringstream info;
        e.print_info(info);
        std::istringstream words(info.str());
        std::string        text, word;
        while (words >> word)
          text += (text.empty() ? "" : " ") + word;
        throw InputError(text + "\n(Run 'capsule-ft --print-parameters' to see "
                                "every entry with its allowed values.)");
      }
  }



  std::vector<double>
  ParameterReader::get_doubles(const dealii::ParameterHandler &prm,
                               const std::string              &entry)
  {
    return dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get(entry)));
  }



  std::string
  ParameterReader::entry_error(const std::string &section,
                               const std::string &entry,
                               const std::string &problem)
  {
    return "parameter <" + entry + "> in subsection <" + section +
           ">: " + problem;
  }
} // namespace Capsule
