#include "hbird/matfile/mat_variable.h"

#include <fmt/format.h>

#include <filesystem>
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
  if (!written) {
    throw OutputError(
        fmt::format("cannot write '{}': matio failed to write it", path));
  }
  workspace.Install(name, path);
}

}  // namespace hbird
