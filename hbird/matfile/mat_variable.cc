#include "hbird/matfile/mat_variable.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "hbird/base/atomic_file.h"
#include "hbird/base/private_workspace.h"

namespace hbird {
namespace {

// matio copies the data unless told not to; names it copies too.
MatVariable Create(std::string_view name, matio_classes class_type,
                   matio_types data_type, std::size_t rows, std::size_t cols,
                   const void* data, int options = 0) {
  std::size_t dims[2] = {rows, cols};
  const std::string name_text(name);
  matvar_t* variable = Mat_VarCreate(name_text.c_str(), class_type, data_type,
                                     2, dims, const_cast<void*>(data), options);
  if (variable == nullptr) {
    throw std::runtime_error(
        fmt::format("matio: cannot create variable '{}'", name));
  }
  return MatVariable(variable);
}

// True if `bytes` is one whole zlib stream (inflates to its end, nothing
// after it).
bool IsWholeZlibStream(const std::string& bytes) {
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) return false;
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  std::vector<Bytef> sink(1 << 16);
  int status = Z_OK;
  while (status == Z_OK) {
    stream.next_out = sink.data();
    stream.avail_out = static_cast<uInt>(sink.size());
    status = inflate(&stream, Z_NO_FLUSH);
  }
  const bool whole = status == Z_STREAM_END && stream.avail_in == 0;
  inflateEnd(&stream);
  return whole;
}

// libmatio does not report a failed write: on a full disk it leaves a
// truncated file whose tags even agree with its length, and Mat_Close
// succeeds. So the file is checked here: a MAT 5 file is a 128-byte header
// and a sequence of top-level elements, each an 8-byte tag (type, byte
// count) and its bytes (miMATRIX padded to 8 bytes; miCOMPRESSED a zlib
// stream, which must inflate to its end). Whole means exactly `variables`
// elements ending at the end of the file. Written on this machine, so in
// its byte order.
bool MatFileIsWhole(const std::string& path, std::size_t variables) {
  constexpr std::uint32_t kMiMatrix = 14;
  constexpr std::uint32_t kMiCompressed = 15;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t at = 128;
  std::size_t elements = 0;
  while (at < size) {
    std::uint32_t tag[2] = {0, 0};
    if (at + sizeof tag > size) return false;
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(reinterpret_cast<char*>(tag), sizeof tag)) return false;
    std::uint64_t bytes = tag[1];
    if (tag[0] == kMiMatrix) bytes = (bytes + 7) / 8 * 8;
    if (at + sizeof tag + bytes > size) return false;
    if (tag[0] == kMiCompressed) {
      std::string data(bytes, '\0');
      if (!in.read(data.data(), static_cast<std::streamsize>(bytes)) ||
          !IsWholeZlibStream(data)) {
        return false;
      }
    }
    at += sizeof tag + bytes;
    ++elements;
  }
  return at == size && elements == variables;
}

}  // namespace

MatVariable MatMatrix(std::string_view name, std::size_t rows, std::size_t cols,
                      const std::vector<double>& values) {
  if (values.size() != rows * cols) {
    throw std::invalid_argument(
        fmt::format("matio: '{}' has {} values, expected {} x {}", name,
                    values.size(), rows, cols));
  }
  static const double kNoData = 0.0;  // matio wants a pointer even for 0 x 0
  return Create(name, MAT_C_DOUBLE, MAT_T_DOUBLE, rows, cols,
                values.empty() ? &kNoData : values.data());
}

MatVariable MatColumn(std::string_view name,
                      const std::vector<double>& values) {
  return MatMatrix(name, values.size(), 1, values);
}

MatVariable MatScalar(std::string_view name, double value) {
  return MatMatrix(name, 1, 1, {value});
}

MatVariable MatUint64(std::string_view name, std::uint64_t value) {
  return Create(name, MAT_C_UINT64, MAT_T_UINT64, 1, 1, &value);
}

MatVariable MatLogicalColumn(std::string_view name,
                             const std::vector<bool>& values) {
  std::vector<std::uint8_t> bytes(values.begin(), values.end());
  static const std::uint8_t kNoData = 0;
  return Create(name, MAT_C_UINT8, MAT_T_UINT8, bytes.size(), 1,
                bytes.empty() ? &kNoData : bytes.data(), MAT_F_LOGICAL);
}

MatVariable MatString(std::string_view name, std::string_view text) {
  static const char kNoData = 0;
  return Create(name, MAT_C_CHAR, MAT_T_UTF8, 1, text.size(),
                text.empty() ? &kNoData : text.data());
}

MatVariable MatStringCell(std::string_view name, std::size_t rows,
                          std::size_t cols,
                          const std::vector<std::string>& values) {
  if (values.size() != rows * cols) {
    throw std::invalid_argument(
        fmt::format("matio: cell '{}' has {} strings, expected {} x {}", name,
                    values.size(), rows, cols));
  }
  MatVariable cell = Create(name, MAT_C_CELL, MAT_T_CELL, rows, cols, nullptr);
  for (std::size_t i = 0; i < values.size(); ++i) {
    // The cell takes ownership of its elements.
    Mat_VarSetCell(cell.get(), static_cast<int>(i),
                   MatString("", values[i]).release());
  }
  return cell;
}

MatVariable MatStruct(std::string_view name, std::vector<MatVariable> fields) {
  std::vector<std::vector<MatVariable>> elements;
  elements.push_back(std::move(fields));
  return MatStructArray(name, std::move(elements));
}

MatVariable MatStructArray(std::string_view name,
                           std::vector<std::vector<MatVariable>> elements) {
  std::vector<std::string> names;
  if (!elements.empty()) {
    for (const MatVariable& field : elements.front()) {
      names.push_back(field->name);
    }
  }
  std::vector<const char*> name_pointers;
  for (const std::string& field_name : names) {
    name_pointers.push_back(field_name.c_str());
  }
  name_pointers.push_back(nullptr);
  const std::size_t dims[2] = {1, elements.size()};
  const std::string name_text(name);
  matvar_t* variable =
      Mat_VarCreateStruct2(name_text.c_str(), 2, dims, name_pointers.data());
  if (variable == nullptr) {
    throw std::runtime_error(
        fmt::format("matio: cannot create struct '{}'", name));
  }
  MatVariable result(variable);
  for (std::size_t index = 0; index < elements.size(); ++index) {
    if (elements[index].size() != names.size()) {
      throw std::invalid_argument(fmt::format(
          "matio: struct '{}' element {} has other fields", name, index + 1));
    }
    for (MatVariable& field : elements[index]) {
      const std::string field_name = field->name;
      // The struct takes ownership of its fields.
      Mat_VarSetStructFieldByName(result.get(), field_name.c_str(), index,
                                  field.release());
    }
  }
  return result;
}

void WriteMatFile(const std::string& path, const std::string& header,
                  const std::vector<const matvar_t*>& variables) {
  // libmatio opens by name and follows links: it writes into a private
  // directory of ours beside `path`, and the finished file is renamed into
  // place (a failure leaves nothing but what was there).
  const std::filesystem::path destination(path);
  const PrivateWorkspace workspace(destination.parent_path().string());
  const std::string name = destination.filename().string();
  const std::string partial = workspace.PathOf(name);
  mat_t* file = Mat_CreateVer(partial.c_str(), header.c_str(), MAT_FT_MAT5);
  if (file == nullptr) {
    throw OutputError(
        fmt::format("cannot write '{}': matio cannot create it", path));
  }
  bool written = true;
  for (const matvar_t* variable : variables) {
    written = written && Mat_VarWrite(file, const_cast<matvar_t*>(variable),
                                      MAT_COMPRESSION_ZLIB) == 0;
  }
  written = Mat_Close(file) == 0 && written;
  if (!written || !MatFileIsWhole(partial, variables.size())) {
    throw OutputError(fmt::format(
        "cannot write '{}': matio failed to write it whole (is the disk "
        "full?)",
        path));
  }
  workspace.Install(name, path);
}

}  // namespace hbird
