// The curves.csv reader: FileError or a table with the required columns, all of one length.
#include "render/curves_file.h"
#include "sim/file_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace farlab;
  try {
    const render::CurveTable table = render::parse_curves(fuzz::as_text(data, size), "curves.csv");
    fuzz::require(table.names.size() == table.columns.size(), "one column per name");
    for (std::string_view required : render::kRequiredCurveColumns)
      fuzz::require(table.find(required) != nullptr, "the required columns are there");
    for (const auto& column : table.columns) fuzz::require(column.size() == table.rows(), "columns of one length");
  } catch (const FileError&) {
  }
  return 0;
}
