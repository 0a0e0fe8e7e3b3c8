// The ParaView plugin's server-manager XML against the library's one definition of each
// setting (Core/obscurance/Settings.h, Directions.h): the direction counts offered, the
// defaults, the distance functions' order, and what the documentation says of them.
#include "obscurance/Directions.h"
#include "obscurance/Preview.h" // DefaultPreviewDirections
#include "obscurance/Settings.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string ReadFile(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every <*VectorProperty name="NAME" ...>...</*VectorProperty> of the XML.
std::vector<std::string> Properties(const std::string& xml, const std::string& name)
{
  std::vector<std::string> found;
  const std::regex property("<(Int|Double)VectorProperty name=\"" + name + "\"[\\s\\S]*?</\\1VectorProperty>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), property); it != std::sregex_iterator(); ++it)
  {
    found.push_back(it->str());
  }
  return found;
}

std::string Attribute(const std::string& element, const std::string& attribute)
{
  std::smatch match;
  const std::regex pattern(attribute + "=\"([^\"]*)\"");
  return std::regex_search(element, match, pattern) ? match[1].str() : std::string();
}

std::vector<std::string> EntryValues(const std::string& element, const std::string& what)
{
  std::vector<std::string> values;
  const std::regex entry("<Entry value=\"([^\"]*)\" text=\"([^\"]*)\"/>");
  for (auto it = std::sregex_iterator(element.begin(), element.end(), entry); it != std::sregex_iterator(); ++it)
  {
    values.push_back((*it)[what == "value" ? 1 : 2].str());
  }
  return values;
}
} // namespace

TEST_CASE("ParaView XML: the settings' enumerations and defaults are the library's")
{
  const std::string xml = ReadFile(OBSCURANCE_SOURCE_DIR "/ParaView/Plugin/ObscuranceFilters.xml");
  REQUIRE(!xml.empty());

  const std::vector<std::string> directions = Properties(xml, "NumberOfDirections");
  REQUIRE(directions.size() >= 2); // Obscurance and Sparse Obscurance
  std::vector<std::string> counts;
  for (int count : obscurance::DirectionCounts)
  {
    counts.push_back(std::to_string(count));
  }
  for (const std::string& p : directions)
  {
    CHECK(EntryValues(p, "value") == counts);
    CHECK(EntryValues(p, "text") == counts);
    const std::string defaults = Attribute(p, "default_values");
    CHECK((defaults == std::to_string(obscurance::DefaultNumberOfDirections) ||
      defaults == std::to_string(obscurance::DefaultPreviewDirections)));
  }

  const std::vector<std::string> functions = Properties(xml, "DistanceFunction");
  REQUIRE(!functions.empty());
  for (const std::string& p : functions)
  {
    CHECK(Attribute(p, "default_values") == std::to_string(obscurance::DefaultDistanceFunction));
    const std::vector<std::string> values = EntryValues(p, "value");
    const std::vector<std::string> texts = EntryValues(p, "text");
    REQUIRE(values.size() == static_cast<std::size_t>(obscurance::NumberOfDistanceFunctions));
    for (int f = 0; f < obscurance::NumberOfDistanceFunctions; ++f)
    {
      CHECK(values[f] == std::to_string(f));
      std::string words = texts[f]; // "Square Root" is SquareRoot with spaces
      words.erase(std::remove(words.begin(), words.end(), ' '), words.end());
      CHECK(words == obscurance::DistanceFunctionName(f));
    }
  }

  // What Automatic Max Distance is said to do, wherever it is documented.
  const std::string factor = std::to_string(static_cast<int>(obscurance::AutomaticMaxDistanceFactor));
  int documented = 0;
  for (const std::string& p : Properties(xml, "AutomaticMaxDistance"))
  {
    CHECK(Attribute(p, "default_values") == "1");
    std::smatch doc;
    if (std::regex_search(p, doc, std::regex("<Documentation>([\\s\\S]*?)</Documentation>")))
    {
      ++documented;
      INFO(doc[1].str());
      CHECK(doc[1].str().find(factor + " times the smallest spacing") != std::string::npos);
      CHECK(doc[1].str().find("diagonal") == std::string::npos);
    }
  }
  CHECK(documented >= 1);
}

TEST_CASE("docs/paraview.md says what Automatic Max Distance does")
{
  const std::string page = ReadFile(OBSCURANCE_SOURCE_DIR "/docs/paraview.md");
  REQUIRE(!page.empty());
  const std::string factor = std::to_string(static_cast<int>(obscurance::AutomaticMaxDistanceFactor));
  const std::size_t at = page.find("*Automatic Max Distance*");
  REQUIRE(at != std::string::npos);
  // Markdown wraps lines: compare with the whitespace collapsed.
  const std::string sentence =
    std::regex_replace(page.substr(at, 160), std::regex("\\s+"), std::string(" "));
  INFO(sentence);
  CHECK(sentence.find(factor + " times the smallest spacing") != std::string::npos);
  CHECK(sentence.find("diagonal") == std::string::npos);
}
