#include "hbird/scenario/yaml_document.h"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "hbird/base/utf8_text.h"
#include "hbird/scenario/scenario_error.h"

namespace hbird {
namespace {

// Raised inside the event handler to stop the parser at the first node
// over the bound (the parser would otherwise read the whole file first).
struct ExpansionExceeded {
  YAML::Mark mark;
  bool cycle;  // an alias inside its own anchor: endless, not just large
};

// Where each document of a YAML stream starts, and how many nodes the
// stream has with every alias expanded, from the parser's events.
class DocumentEvents : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    marks.push_back(mark);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    for (const Open_& open : open_) {
      if (open.anchor == anchor && anchor != YAML::NullAnchor) {
        throw ExpansionExceeded{mark, true};
      }
    }
    const auto it = anchored_.find(anchor);
    Add(mark, it == anchored_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&,
                YAML::anchor_t anchor, const std::string&) override {
    Leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&,
                       YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, anchor);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&,
                  YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    Open(mark, anchor);
  }
  void OnMapEnd() override { Close(); }

  std::vector<YAML::Mark> marks;

 private:
  struct Open_ {
    YAML::anchor_t anchor;
    std::uint64_t nodes;  // itself and everything inside, aliases expanded
  };

  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) anchored_[anchor] = 1;
    Add(mark, 1);
  }
  void Open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    Add(mark, 1);
    open_.push_back({anchor, 1});
  }
  void Close() {
    if (open_.empty()) return;
    const Open_ done = open_.back();
    open_.pop_back();
    if (done.anchor != YAML::NullAnchor) anchored_[done.anchor] = done.nodes;
    // Open() already counted the collection itself in its parent.
    if (!open_.empty()) open_.back().nodes += done.nodes - 1;
  }
  // `count` more nodes at `mark`, in the collection being read and in the
  // stream; both saturate at the bound.
  void Add(const YAML::Mark& mark, std::uint64_t count) {
    count = std::min(count, kMaxYamlExpandedNodes + 1);
    total_ += count;
    if (!open_.empty()) {
      open_.back().nodes =
          std::min(open_.back().nodes + count, kMaxYamlExpandedNodes + 1);
    }
    if (total_ > kMaxYamlExpandedNodes) throw ExpansionExceeded{mark, false};
  }

  std::map<YAML::anchor_t, std::uint64_t> anchored_;
  std::vector<Open_> open_;
  std::uint64_t total_ = 0;
};

}  // namespace

// Not YAML::LoadAll: in yaml-cpp 0.7 it never returns on some malformed
// streams (a lone ","), whose parser keeps reporting a document without
// reading on. A document that starts where the last one did ends the count.
YAML::Node LoadYamlDocument(const std::string& yaml_text,
                            const std::string& source_name) {
  constexpr int kMostDocumentsCounted = 100;
  // YAML is Unicode text; yaml-cpp reads other bytes but writes each back as
  // U+FFFD, so a name would not survive its own resolved scenario.
  if (const auto bad = FirstInvalidUtf8Byte(yaml_text)) {
    const std::string_view before(yaml_text.data(), *bad);
    const std::size_t line_start = before.rfind('\n');
    const std::size_t line =
        static_cast<std::size_t>(
            std::count(before.begin(), before.end(), '\n')) + 1;
    const std::size_t column =
        line_start == std::string_view::npos ? *bad + 1 : *bad - line_start;
    throw ScenarioError(fmt::format(
        "{}:{}:{}: expected UTF-8 text, got the byte 0x{:02X} (save the file "
        "as UTF-8)",
        source_name, line, column,
        static_cast<unsigned char>(yaml_text[*bad])));
  }
  DocumentEvents events;
  int documents = 0;
  try {
    std::istringstream stream(yaml_text);
    YAML::Parser parser(stream);
    while (documents < kMostDocumentsCounted &&
           parser.HandleNextDocument(events)) {
      ++documents;
      const std::size_t n = events.marks.size();
      if (n >= 2 && events.marks[n - 1].pos == events.marks[n - 2].pos) {
        const YAML::Mark& mark = events.marks.back();
        throw ScenarioError(fmt::format(
            "{}:{}:{}: YAML syntax error: no document can be read from here",
            source_name, mark.line + 1, mark.column + 1));
      }
    }
    if (documents > 1) {
      const YAML::Mark& mark = events.marks[1];
      throw ScenarioError(
          fmt::format("{}:{}:{}: expected one YAML document, got {}{}",
                      source_name, mark.line + 1, mark.column + 1, documents,
                      documents == kMostDocumentsCounted ? " or more" : ""));
    }
    return documents == 0 ? YAML::Node() : YAML::Load(yaml_text);
  } catch (const ExpansionExceeded& exceeded) {
    throw ScenarioError(fmt::format(
        "{}:{}:{}: {}", source_name, exceeded.mark.line + 1,
        exceeded.mark.column + 1,
        exceeded.cycle
            ? std::string("YAML alias inside its own anchor (expected a "
                          "document without cycles)")
            : fmt::format("YAML aliases expand to more than {} nodes "
                          "(expected a document that stays small when its "
                          "aliases are expanded)",
                          kMaxYamlExpandedNodes)));
  } catch (const YAML::ParserException& error) {
    throw ScenarioError(fmt::format("{}:{}:{}: YAML syntax error: {}",
                                    source_name, error.mark.line + 1,
                                    error.mark.column + 1, error.msg));
  } catch (const YAML::Exception& error) {
    throw ScenarioError(
        fmt::format("{}: YAML syntax error: {}", source_name, error.msg));
  }
}

}  // namespace hbird
