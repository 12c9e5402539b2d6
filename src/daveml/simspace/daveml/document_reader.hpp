#pragma once
/// Reading a DAVE-ML file (DAVEfunc, AIAA S-119) into a daveml::Document with pugixml.

#include <filesystem>
#include <string_view>

#include "simspace/core/error.hpp"
#include "simspace/daveml/document.hpp"

namespace simspace::daveml {

/// Reads the DAVEfunc file `file`: its fileHeader, variableDefs (with MathML calculations),
/// breakpointDefs, griddedTableDefs, functions and checkData. Only the elements listed in
/// docs/dave-ml.md are read; the others of DAVE-ML's vocabulary are refused. Throws InputError
/// with the file, the line and the element path for an unreadable file, malformed XML, a root
/// that is not DAVEfunc, an element simspace does not support (ungriddedTableDef, an unknown
/// MathML element), a missing required attribute or a number that does not parse. Only a
/// regular file of at most k_max_input_file_bytes is read (core/input_file.hpp); one that
/// cannot be read is reported at `named_at`, the key that named it, when given.
Document read_document(const std::filesystem::path& file, const SourceLocation& named_at = {});

/// As read_document, from the text `xml` reported as if it had been read from `file_name`.
Document parse_document(std::string_view xml, const std::string& file_name);

}  // namespace simspace::daveml
