#include <capsule/base/input_error.h>
#include <capsule/base/parameter_reader.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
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
    refuse_repeated_entries(input, filename);
    input.clear();
    input.seekg(0);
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



  void
  ParameterReader::scan(
    std::istream                                          &input,
    const std::function<void(const std::string &path,
                             const std::string &key,
                             const std::string &value,
                             unsigned int       line,
                             const std::string &comment)> &visit)
  {
    const auto trim = [](const std::string &s) {
      const auto a = s.find_first_not_of(" \t");
      const auto b = s.find_last_not_of(" \t");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    std::vector<std::string> sections;
    std::string              line, joined, comment;
    unsigned int             number = 0, start = 0;
    while (std::getline(input, line))
      {
        ++number;
        if (joined.empty())
          start = number;
        // A trailing backslash continues the line, as deal.II reads it.
        const auto last = line.find_last_not_of(" \t");
        if (last != std::string::npos && line[last] == '\\')
          {
            joined += line.substr(0, last) + " ";
            continue;
          }
        joined += line;
        const std::string text = joined.substr(0, joined.find('#'));
        const std::string note = joined.find('#') == std::string::npos ?
                                   std::string() :
                                   trim(joined.substr(joined.find('#') + 1));
        joined.clear();
        std::istringstream words(text);
        std::string        keyword, rest;
        if (!(words >> keyword))
          {
            // A comment line adds to the documentation of the next entry;
            // a blank line ends it.
            comment = note.empty() && trim(text).empty() &&
                          line.find('#') == std::string::npos ?
                        std::string() :
                        comment + " " + note;
            continue;
          }
        std::getline(words, rest);
        if (keyword == "subsection")
          sections.push_back(trim(rest));
        else if (keyword == "end" && !sections.empty())
          sections.pop_back();
        else if (keyword == "set" && rest.find('=') != std::string::npos)
          {
            std::string path;
            for (const auto &section : sections)
              path += (path.empty() ? "" : "/") + section;
            visit(path,
                  trim(rest.substr(0, rest.find('='))),
                  trim(rest.substr(rest.find('=') + 1)),
                  start,
                  comment);
          }
        comment.clear();
      }
  }



  void
  ParameterReader::refuse_repeated_entries(std::istream      &input,
                                           const std::string &filename)
  {
    // deal.II lets the later of two 'set' lines win silently; a repeated
    // key is almost always an edit that forgot the first one.
    std::map<std::string, unsigned int> first_line;
    scan(input,
         [&](const std::string &path,
             const std::string &key,
             const std::string &,
             const unsigned int line,
             const std::string &) {
           const auto [it, inserted] =
             first_line.emplace(path + "/" + key, line);
           if (!inserted)
             throw InputError("Lines <" + std::to_string(it->second) +
                              "> and <" + std::to_string(line) + "> of file <" +
                              filename + "> both set <" + key + ">" +
                              (path.empty() ? std::string(" at the top level") :
                                              " in subsection <" + path + ">") +
                              "; keep one of them.");
         });
  }



  std::map<std::string, std::string>
  ParameterReader::entries(const dealii::ParameterHandler &prm)
  {
    std::stringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
    std::map<std::string, std::string> values;
    scan(text,
         [&](const std::string &path,
             const std::string &key,
             const std::string &value,
             unsigned int,
             const std::string &) {
           values[path.empty() ? key : path + "/" + key] = value;
         });
    return values;
  }



  const std::string ParameterReader::resumable_note =
    " May change when the run is resumed (--resume).";



  std::set<std::string>
  ParameterReader::entries_resumable(const dealii::ParameterHandler &prm)
  {
    std::stringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::PRM);
    // The documentation is wrapped into lines: compare it with its spaces
    // collapsed.
    const auto collapsed = [](const std::string &s) {
      std::istringstream words(s);
      std::string        word, out;
      while (words >> word)
        out += (out.empty() ? "" : " ") + word;
      return out;
    };
    const std::string     note = collapsed(resumable_note);
    std::set<std::string> keys;
    scan(text,
         [&](const std::string &path,
             const std::string &key,
             const std::string &,
             unsigned int,
             const std::string &comment) {
           if (collapsed(comment).find(note) != std::string::npos)
             keys.insert(path.empty() ? key : path + "/" + key);
         });
    return keys;
  }



  std::string
  ParameterReader::entry_error(const std::string &section,
                               const std::string &entry,
                               const std::string &problem)
  {
    return "parameter <" + entry + "> in subsection <" + section +
           ">: " + problem;
  }



  std::map<std::string, std::string>
  ParameterReader::canonical_entries(
    std::map<std::string, std::string>        entries,
    const std::map<std::string, std::string> &moved,
    const std::map<std::string, std::string> &defaults)
  {
    for (const auto &[old_key, new_key] : moved)
      {
        const auto old_entry = entries.find(old_key);
        if (old_entry != entries.end() && !old_entry->second.empty())
          {
            entries[new_key]  = old_entry->second;
            old_entry->second = "";
          }
      }
    for (const auto &[key, value] : defaults)
      entries.emplace(key, value);
    return entries;
  }
} // namespace Capsule
