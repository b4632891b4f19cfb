#include "hbird/plant/mjcf_loader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string_view>

#include "hbird/base/single_line.h"
#include "hbird/base/text_file.h"
#include "hbird/plant/mjcf_error.h"
#include "hbird/plant/plant.h"

namespace hbird {
namespace {

// mjVFS is about 2 MB (mjMAXVFS names of mjMAXVFSNAME bytes): on the heap,
// its buffers freed by mj_deleteVFS on every path out.
struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};
using UniqueVfs = std::unique_ptr<mjVFS, VfsDeleter>;

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// The name without directories, as MuJoCo strips it ('/' and '\').
std::string_view BaseName(std::string_view path) {
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string_view::npos ? path : path.substr(slash + 1);
}

// MuJoCo 2.2.2's mjuu_isabspath and mjuu_makefullname.
bool IsAbsolute(std::string_view path) {
  return !path.empty() && (path[0] == '/' || path[0] == '\\' ||
                           path.find(":/") != std::string_view::npos ||
                           path.find(":\\") != std::string_view::npos);
}
std::string FullName(const std::string& model_dir, const std::string& dir,
                     const std::string& file) {
  if (IsAbsolute(file)) return file;
  if (IsAbsolute(dir)) return dir + file;
  return model_dir + dir + file;
}

struct Attribute {
  std::string name;  // lower case
  std::string value;
};
struct Element {
  std::string name;  // lower case
  std::vector<Attribute> attributes;
  int line = 0;
};

// A start tag's contents from the MJCF text, in document order. Refuses
// what tinyxml2 (MuJoCo's parser) would read differently from this scan:
// declarations (DOCTYPE can define entities), unknown entities, tags or
// comments that do not end.
class XmlScanner {
 public:
  XmlScanner(const std::string& text, const std::string& file)
      : text_(text), file_(file) {}

  void Scan(const std::function<void(const Element&)>& on_element) {
    // A UTF-8 byte order mark, as tinyxml2 skips it.
    std::size_t pos = text_.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while (true) {
      // MJCF has no text outside its tags: anything else is not a model
      // (and MuJoCo's parser would quote it in its message).
      const std::size_t lt = text_.find('<', pos);
      const std::size_t end = lt == std::string::npos ? text_.size() : lt;
      for (std::size_t i = pos; i < end; ++i) {
        if (!Space(text_[i])) {
          Fail(i, "expected XML tags only, got text outside a tag");
        }
      }
      if (lt == std::string::npos) break;
      pos = lt;
      const std::string_view rest = std::string_view(text_).substr(pos);
      if (rest.substr(0, 4) == "<!--") {
        pos = Past(pos + 4, "-->", "comment");
      } else if (rest.substr(0, 9) == "<![CDATA[") {
        pos = Past(pos + 9, "]]>", "CDATA section");
      } else if (rest.substr(0, 2) == "<?") {
        pos = Past(pos + 2, "?>", "processing instruction");
      } else if (rest.substr(0, 2) == "<!") {
        Fail(pos, "a declaration (<!DOCTYPE ...>) is not read");
      } else if (rest.substr(0, 2) == "</") {
        pos = Past(pos + 2, ">", "end tag");
      } else {
        pos = StartTag(pos + 1, on_element);
      }
    }
  }

 private:
  [[noreturn]] void Fail(std::size_t pos, const std::string& what) const {
    const long line =
        1 + std::count(text_.begin(),
                       text_.begin() + static_cast<std::ptrdiff_t>(
                                           std::min(pos, text_.size())),
                       '\n');
    throw ModelError(
        fmt::format("{}:{}: cannot read the MJCF: {}", file_, line, what));
  }
  std::size_t Past(std::size_t pos, std::string_view end, const char* what) {
    const std::size_t at = text_.find(end, pos);
    if (at == std::string::npos)
      Fail(pos, fmt::format("a {} that does not end", what));
    return at + end.size();
  }
  static bool Space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
  }
  void SkipSpace(std::size_t& pos) const {
    while (pos < text_.size() && Space(text_[pos])) ++pos;
  }
  std::string Name(std::size_t& pos) const {
    const std::size_t begin = pos;
    while (pos < text_.size() && !Space(text_[pos]) && text_[pos] != '=' &&
           text_[pos] != '/' && text_[pos] != '>' && text_[pos] != '<') {
      ++pos;
    }
    if (pos == begin) Fail(pos, "expected a name in a tag");
    return Lower(std::string_view(text_).substr(begin, pos - begin));
  }
  // tinyxml2's entities: the five named ones and character references.
  std::string Decode(std::string_view value, std::size_t pos) const {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (value[i] != '&') {
        out += value[i];
        continue;
      }
      const std::size_t semicolon = value.find(';', i);
      if (semicolon == std::string_view::npos) {
        Fail(pos, "an '&' without ';' in an attribute value");
      }
      const std::string_view entity = value.substr(i + 1, semicolon - i - 1);
      static const std::map<std::string_view, char> kNamed = {{"lt", '<'},
                                                              {"gt", '>'},
                                                              {"amp", '&'},
                                                              {"quot", '"'},
                                                              {"apos", '\''}};
      if (const auto it = kNamed.find(entity); it != kNamed.end()) {
        out += it->second;
      } else if (entity.size() >= 2 && entity[0] == '#') {
        const bool hex = entity[1] == 'x' || entity[1] == 'X';
        const std::string digits(entity.substr(hex ? 2 : 1));
        char* end = nullptr;
        const unsigned long code =
            std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
        if (digits.empty() || *end != '\0' || code == 0 || code > 0x7f) {
          // Outside ASCII a file name's bytes would depend on the encoding.
          Fail(pos, "a character reference outside ASCII in an attribute");
        }
        out += static_cast<char>(code);
      } else {
        Fail(pos, "an unknown entity in an attribute value");
      }
      i = semicolon;
    }
    return out;
  }
  std::size_t StartTag(std::size_t pos,
                       const std::function<void(const Element&)>& on_element) {
    const std::size_t tag = pos - 1;
    Element element;
    element.line = static_cast<int>(
        1 + std::count(text_.begin(),
                       text_.begin() + static_cast<std::ptrdiff_t>(tag), '\n'));
    element.name = Name(pos);
    while (true) {
      SkipSpace(pos);
      if (pos >= text_.size()) Fail(tag, "a tag that does not end");
      if (text_[pos] == '>') {
        ++pos;
        break;
      }
      if (text_.compare(pos, 2, "/>") == 0) {
        pos += 2;
        break;
      }
      Attribute attribute;
      attribute.name = Name(pos);
      SkipSpace(pos);
      if (pos >= text_.size() || text_[pos] != '=') {
        Fail(pos,
             fmt::format("expected '=' after attribute {}", attribute.name));
      }
      ++pos;
      SkipSpace(pos);
      if (pos >= text_.size() || (text_[pos] != '"' && text_[pos] != '\'')) {
        Fail(pos, fmt::format("expected a quoted value of attribute {}",
                              attribute.name));
      }
      const char quote = text_[pos];
      const std::size_t end = text_.find(quote, pos + 1);
      if (end == std::string::npos)
        Fail(pos, "a quoted value that does not end");
      attribute.value =
          Decode(std::string_view(text_).substr(pos + 1, end - pos - 1), pos);
      pos = end + 1;
      element.attributes.push_back(std::move(attribute));
    }
    on_element(element);
    return pos;
  }

  const std::string& text_;
  const std::string& file_;
};

// What a scan of the model and its includes found.
struct Scan {
  std::string model_dir;  // MuJoCo's modelfiledir: with its '/', or ""
  std::string meshdir;    // the last <compiler> that sets each wins
  std::string texturedir;
  bool strippath = false;
  struct Asset {
    std::string element;
    std::string attribute;
    std::string file;
    std::string named_by;
  };
  std::vector<Asset> assets;
  std::vector<MjcfFileReference> files;      // model and includes, in order
  std::map<std::string, std::string> texts;  // path -> contents read
  std::size_t total_bytes = 0;
};

std::string Describe(const std::string& file, const Element& element,
                     const std::string& attribute) {
  return fmt::format("{}:{}: <{} {}>", file, element.line, element.name,
                     attribute);
}

// Reads `reference` through the bounded reader, within the total.
const std::string& ReadModelFile(Scan& scan,
                                 const MjcfFileReference& reference) {
  if (const auto it = scan.texts.find(reference.path); it != scan.texts.end()) {
    return it->second;
  }
  std::string text;
  try {
    text = ReadTextFile(reference.path, kMaxModelFileBytes, "model file");
  } catch (const TextFileError& error) {
    throw ModelError(
        reference.named_by.empty()
            ? std::string(error.what())
            : fmt::format("{}: {}", reference.named_by, error.what()));
  }
  scan.total_bytes += text.size();
  if (scan.total_bytes > kMaxModelTotalBytes) {
    throw ModelError(
        fmt::format("{}: the model's files are more than {} bytes together",
                    reference.path, kMaxModelTotalBytes));
  }
  return scan.texts.emplace(reference.path, std::move(text)).first->second;
}

void ScanDocument(Scan& scan, const MjcfFileReference& document, int depth) {
  // MuJoCo refuses a file included twice; this stops a cycle before that.
  for (const MjcfFileReference& seen : scan.files) {
    if (Lower(seen.path) == Lower(document.path)) {
      throw ModelError(fmt::format("{}: {} is included twice",
                                   document.named_by, document.path));
    }
  }
  if (depth > 32) {
    throw ModelError(
        fmt::format("{}: includes nested deeper than 32", document.named_by));
  }
  scan.files.push_back(document);
  const std::string text = ReadModelFile(scan, document);
  XmlScanner(text, document.path).Scan([&](const Element& element) {
    for (const Attribute& attribute : element.attributes) {
      const std::string& name = attribute.name;
      if (element.name == "compiler") {
        if (name == "meshdir") scan.meshdir = attribute.value;
        if (name == "texturedir") scan.texturedir = attribute.value;
        if (name == "strippath") scan.strippath = attribute.value == "true";
        continue;
      }
      if (name.rfind("file", 0) != 0) continue;
      const std::string where = Describe(document.path, element, name);
      if (element.name == "include" && name == "file") {
        // MuJoCo prefixes the model's directory even to an absolute path,
        // and every include is relative to the top model's directory.
        ScanDocument(scan, {scan.model_dir + attribute.value, where},
                     depth + 1);
      } else if (element.name == "mesh" || element.name == "skin" ||
                 element.name == "hfield" || element.name == "texture") {
        scan.assets.push_back({element.name, name, attribute.value, where});
      } else {
        throw ModelError(fmt::format(
            "{}: hbird reads the files of include, mesh, skin, hfield and "
            "texture only",
            where));
      }
    }
  });
}

Scan ScanModel(const std::string& model_path) {
  Scan scan;
  const std::size_t slash = model_path.find_last_of("/\\");
  scan.model_dir =
      slash == std::string::npos ? "" : model_path.substr(0, slash + 1);
  ScanDocument(scan, {model_path, ""}, 0);
  for (std::string* dir : {&scan.meshdir, &scan.texturedir}) {
    if (!dir->empty() && dir->back() != '/' && dir->back() != '\\') {
      *dir += '/';
    }
  }
  for (const Scan::Asset& asset : scan.assets) {
    if (asset.file.empty()) continue;  // MuJoCo: no file, nothing to read
    const std::string file =
        scan.strippath ? std::string(BaseName(asset.file)) : asset.file;
    const std::string& dir =
        asset.element == "texture" ? scan.texturedir : scan.meshdir;
    scan.files.push_back({FullName(scan.model_dir, dir, file), asset.named_by});
  }
  return scan;
}

}  // namespace

std::vector<MjcfFileReference> MjcfFiles(const std::string& model_path) {
  Scan scan = ScanModel(model_path);
  for (const MjcfFileReference& file : scan.files) ReadModelFile(scan, file);
  return scan.files;
}

UniqueMjModel LoadMjcfModel(const std::string& model_path) {
  Scan scan = ScanModel(model_path);
  UniqueVfs vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  // The VFS knows a file by its name without directories, in lower case:
  // two different files of one name cannot both be in it.
  std::map<std::string, std::string> path_of_name;
  for (const MjcfFileReference& file : scan.files) {
    const std::string& text = ReadModelFile(scan, file);
    const std::string name = Lower(BaseName(file.path));
    const std::string where = file.named_by.empty() ? file.path : file.named_by;
    if (name.empty() || name.size() >= static_cast<std::size_t>(mjMAXVFSNAME)) {
      throw ModelError(fmt::format(
          "{}: expected a file name of 1 to {} characters after its "
          "directory",
          where, mjMAXVFSNAME - 1));
    }
    if (const auto it = path_of_name.find(name); it != path_of_name.end()) {
      if (it->second == file.path) continue;
      throw ModelError(fmt::format(
          "{}: {} and {} have the same file name (MuJoCo finds model files "
          "by name, without directories)",
          where, it->second, file.path));
    }
    if (text.empty()) {
      throw ModelError(fmt::format("{}: {} is empty", where, file.path));
    }
    path_of_name[name] = file.path;
    const int added = mj_makeEmptyFileVFS(vfs.get(), name.c_str(),
                                          static_cast<int>(text.size()));
    if (added != 0) {
      throw ModelError(fmt::format(
          "{}: cannot hold {} in MuJoCo's file system ({})", where, file.path,
          added == 1 ? "more than 2000 files" : "out of memory"));
    }
    const int index = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[index], text.data(), text.size());
  }
  char error[1000] = "";
  UniqueMjModel model(
      mj_loadXML(model_path.c_str(), vfs.get(), error, sizeof(error)));
  if (!model) {
    throw ModelError(
        OneLineMjcfError(model_path, error[0] ? error : "unknown error"));
  }
  return model;
}

}  // namespace hbird
