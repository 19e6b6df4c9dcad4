#include "m3plan/model/srdf.hpp"

#include <tinyxml2.h>

#include "m3plan/model/model_error.hpp"

namespace m3plan::model {
namespace {

std::string attribute(const tinyxml2::XMLElement& e, const char* name, const std::string& source) {
  const char* value = e.Attribute(name);
  if (!value || !*value) {
    throw ModelError(source + ": line " + std::to_string(e.GetLineNum()) + ": <" + e.Name() + "> needs a '" + name +
                     "' attribute");
  }
  return value;
}

}  // namespace

SrdfCollisionRules parseSrdf(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(source + ": malformed SRDF: " + (doc.ErrorStr() ? doc.ErrorStr() : "XML error"));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "robot") throw ModelError(source + ": an SRDF's root element must be <robot>");
  SrdfCollisionRules rules;
  if (const char* name = root->Attribute("name")) rules.robotName = name;
  for (const auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "disable_collisions") {
      const char* reason = e->Attribute("reason");
      rules.disabled.push_back({attribute(*e, "link1", source), attribute(*e, "link2", source), reason ? reason : ""});
    } else if (tag == "disable_default_collisions") {
      rules.disabledDefaultLinks.push_back(attribute(*e, "link", source));
    } else if (tag == "enable_collisions") {
      rules.enabled.emplace_back(attribute(*e, "link1", source), attribute(*e, "link2", source));
    }
  }
  return rules;
}

std::string writeSrdf(const SrdfCollisionRules& rules) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  doc.InsertEndChild(doc.NewComment(" Self-collision pairs m3plan never checks; written by `m3plan check-robot`. "));
  auto* root = doc.NewElement("robot");
  root->SetAttribute("name", rules.robotName.c_str());
  doc.InsertEndChild(root);
  for (const auto& pair : rules.disabled) {
    auto* e = doc.NewElement("disable_collisions");
    e->SetAttribute("link1", pair.link1.c_str());
    e->SetAttribute("link2", pair.link2.c_str());
    e->SetAttribute("reason", pair.reason.c_str());
    root->InsertEndChild(e);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace m3plan::model
