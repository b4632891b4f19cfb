// MATLAB/Octave variables through libmatio, owned RAII-style, and writing a
// .mat file atomically. MAT level 5 with zlib compression (MATLAB 7+ and
// Octave read it) and a fixed header text: matio's default header holds the
// creation date, and the same run must give the same bytes.
#ifndef HBIRD_MATFILE_MAT_VARIABLE_H_
#define HBIRD_MATFILE_MAT_VARIABLE_H_

#include <matio.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hbird {

struct MatVarDeleter {
  void operator()(matvar_t* variable) const { Mat_VarFree(variable); }
};
using MatVariable = std::unique_ptr<matvar_t, MatVarDeleter>;

// A rows x cols double matrix from column-major `values` (MATLAB's order).
MatVariable MatMatrix(std::string_view name, std::size_t rows, std::size_t cols,
                      const std::vector<double>& values);
// A column vector.
MatVariable MatColumn(std::string_view name, const std::vector<double>& values);
MatVariable MatScalar(std::string_view name, double value);
// A uint64 scalar (seeds do not fit a double exactly).
MatVariable MatUint64(std::string_view name, std::uint64_t value);
// A column of logicals.
MatVariable MatLogicalColumn(std::string_view name,
                             const std::vector<bool>& values);
// A 1 x n char array of UTF-8 bytes.
MatVariable MatString(std::string_view name, std::string_view text);
// A rows x cols cell array of strings, column-major.
MatVariable MatStringCell(std::string_view name, std::size_t rows,
                          std::size_t cols,
                          const std::vector<std::string>& values);

// A 1 x 1 struct of `fields` (each named by its variable's name), or, with
// MatStructArray, a 1 x n struct array whose elements have the same fields.
MatVariable MatStruct(std::string_view name, std::vector<MatVariable> fields);
MatVariable MatStructArray(std::string_view name,
                           std::vector<std::vector<MatVariable>> elements);

// Writes `variables` to `path`: matio writes into a private workspace beside
// it (base/private_workspace.h: libmatio follows links), and the finished
// file is renamed over `path`, which must be absent or a plain file; nothing
// half-written is left. Throws OutputError naming the path.
void WriteMatFile(const std::string& path, const std::string& header,
                  const std::vector<const matvar_t*>& variables);

}  // namespace hbird

#endif  // HBIRD_MATFILE_MAT_VARIABLE_H_
