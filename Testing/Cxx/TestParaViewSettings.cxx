// SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
// SPDX-License-Identifier: BSD-3-Clause
// The ParaView plugin's server-manager XML against the library's one definition of each
// setting (Core/obscurance/Settings.h, Directions.h): the direction counts offered, the
// defaults, the distance functions' order, and what the documentation says of them.
#include "obscurance/Directions.h"
#include "obscurance/Obscurance.h" // ObscuranceOptions: the exact filter's defaults
#include "obscurance/Preview.h"    // PreviewOptions and the shrink factor's range
#include "obscurance/Settings.h"
#include "obscurance/ViewpointSaliency.h" // DefaultNumberOfViewpoints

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
  const std::regex property(
    "<(Int|Double)VectorProperty name=\"" + name + "\"[\\s\\S]*?</\\1VectorProperty>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), property);
       it != std::sregex_iterator(); ++it)
  {
    found.push_back(it->str());
  }
  return found;
}

/// The <SourceProxy name="NAME" ...>...</SourceProxy> of the XML, empty when there is none.
std::string Proxy(const std::string& xml, const std::string& name)
{
  std::smatch match;
  const std::regex proxy("<SourceProxy name=\"" + name + "\"[\\s\\S]*?</SourceProxy>");
  return std::regex_search(xml, match, proxy) ? match.str() : std::string();
}

/// The one property NAME of a proxy's XML (empty when there is not exactly one).
std::string Property(const std::string& proxy, const std::string& name)
{
  const std::vector<std::string> found = Properties(proxy, name);
  return found.size() == 1 ? found[0] : std::string();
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
  for (auto it = std::sregex_iterator(element.begin(), element.end(), entry);
       it != std::sregex_iterator(); ++it)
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
  }
  // The viewpoints are the same icosphere, with the viewpoint saliency's default.
  const std::string viewpoints = Property(Proxy(xml, "ViewpointSaliency"), "NumberOfViewpoints");
  REQUIRE(!viewpoints.empty());
  CHECK(EntryValues(viewpoints, "value") == counts);
  CHECK(Attribute(viewpoints, "default_values") ==
    std::to_string(obscurance::DefaultNumberOfViewpoints));
  // Each filter's default is its own class's: the preview's is for moving sliders.
  for (const char* exact : { "Obscurance", "SparseObscurance" })
  {
    INFO(exact);
    CHECK(Attribute(Property(Proxy(xml, exact), "NumberOfDirections"), "default_values") ==
      std::to_string(obscurance::DefaultNumberOfDirections));
  }
  CHECK(Attribute(Property(Proxy(xml, "ObscurancePreview"), "NumberOfDirections"),
          "default_values") == std::to_string(obscurance::DefaultPreviewDirections));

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
  const std::string factor =
    std::to_string(static_cast<int>(obscurance::AutomaticMaxDistanceFactor));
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

TEST_CASE("ParaView XML: Visible Voxels Only and the preview's settings are the library's")
{
  const std::string xml = ReadFile(OBSCURANCE_SOURCE_DIR "/ParaView/Plugin/ObscuranceFilters.xml");
  REQUIRE(!xml.empty());
  const obscurance::ObscuranceOptions exact;
  const obscurance::PreviewOptions preview;
  auto defaultOf = [](const std::string& property)
  { return Attribute(property, "default_values"); };
  auto flag = [](bool on) { return std::string(on ? "1" : "0"); };

  // Visible Voxels Only: the exact filter's, a boolean, shown only with an opacity function
  // (ParaView 5.11's decorator tests a proxy property against "null" only).
  const std::string obscuranceProxy = Proxy(xml, "Obscurance");
  REQUIRE(!obscuranceProxy.empty());
  const std::string visible = Property(obscuranceProxy, "VisibleVoxelsOnly");
  REQUIRE(!visible.empty());
  CHECK(Attribute(visible, "command") == "SetVisibleVoxelsOnly");
  CHECK(defaultOf(visible) == flag(exact.VisibleVoxelsOnly));
  CHECK(visible.find("<BooleanDomain") != std::string::npos);
  CHECK(std::regex_search(visible,
    std::regex("<PropertyWidgetDecorator[^>]*property=\"OpacityFunction\"[^>]*value=\"null\""
               "[^>]*inverse=\"1\"")));
  // No decorator compares a proxy property with "" (it hides the widget once one is set).
  CHECK(!std::regex_search(xml, std::regex("property=\"(Opacity|Color)Function\" value=\"\"")));
  CHECK(defaultOf(Property(obscuranceProxy, "DensityMode")) == std::to_string(exact.DensityMode));

  // The preview: vtkImageObscurancePreview, labelled as approximate, with its defaults.
  const std::string previewProxy = Proxy(xml, "ObscurancePreview");
  REQUIRE(!previewProxy.empty());
  CHECK(Attribute(previewProxy, "class") == "vtkImageObscurancePreview");
  CHECK(Attribute(previewProxy, "label").find("approximate") != std::string::npos);
  const std::string shrink = Property(previewProxy, "ShrinkFactor");
  REQUIRE(!shrink.empty());
  CHECK(defaultOf(shrink) == std::to_string(preview.ShrinkFactor));
  CHECK(defaultOf(shrink) == std::to_string(obscurance::DefaultShrinkFactor));
  std::smatch range;
  REQUIRE(std::regex_search(shrink, range,
    std::regex("<IntRangeDomain name=\"range\" min=\"([0-9]+)\" max=\"([0-9]+)\"/>")));
  CHECK(range[1].str() == std::to_string(obscurance::MinimumShrinkFactor));
  CHECK(range[2].str() == std::to_string(obscurance::MaximumShrinkFactor));
  CHECK(defaultOf(Property(previewProxy, "NumberOfDirections")) ==
    std::to_string(preview.NumberOfDirections));
  CHECK(defaultOf(Property(previewProxy, "AutomaticMaxDistance")) ==
    flag(preview.AutomaticMaxDistance));
  CHECK(defaultOf(Property(previewProxy, "DistanceFunction")) ==
    std::to_string(preview.DistanceFunction));
  CHECK(defaultOf(Property(previewProxy, "DensityMode")) == std::to_string(preview.DensityMode));
  // What the preview lacks is not offered.
  for (const char* absent : { "VisibleVoxelsOnly", "ColorFunction", "PassInputArrays" })
  {
    INFO(absent);
    CHECK(previewProxy.find("name=\"" + std::string(absent) + "\"") == std::string::npos);
  }
}

TEST_CASE("docs/paraview.md says what Automatic Max Distance does")
{
  const std::string page = ReadFile(OBSCURANCE_SOURCE_DIR "/docs/paraview.md");
  REQUIRE(!page.empty());
  const std::string factor =
    std::to_string(static_cast<int>(obscurance::AutomaticMaxDistanceFactor));
  const std::size_t at = page.find("*Automatic Max Distance*");
  REQUIRE(at != std::string::npos);
  // Markdown wraps lines: compare with the whitespace collapsed.
  const std::string sentence =
    std::regex_replace(page.substr(at, 160), std::regex("\\s+"), std::string(" "));
  INFO(sentence);
  CHECK(sentence.find(factor + " times the smallest spacing") != std::string::npos);
  CHECK(sentence.find("diagonal") == std::string::npos);
}

TEST_CASE("ParaView XML: the obscurance array's default name is the library's")
{
  // Every string property labelled "Obscurance Array" (the saliency filters' input, the
  // representation's array) defaults to the name the filters give their output.
  int checked = 0;
  for (const char* file : { "ObscuranceFilters.xml", "ObscuranceRepresentation.xml" })
  {
    const std::string xml = ReadFile(std::string(OBSCURANCE_SOURCE_DIR "/ParaView/Plugin/") + file);
    const std::regex property("<StringVectorProperty[^>]*label=\"Obscurance Array\"[^>]*>");
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), property);
         it != std::sregex_iterator(); ++it)
    {
      INFO(file << ": " << it->str());
      const std::string defaults = Attribute(it->str(), "default_values");
      CHECK(defaults == obscurance::ObscuranceArrayName);
      ++checked;
    }
  }
  CHECK(checked >= 2);
}
