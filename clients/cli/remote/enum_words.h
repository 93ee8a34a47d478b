// The command line's words for the API's enums: a value's name without its enum's prefix, in
// lower case (FRAME_ENCODING_PNG <-> "png", COLOUR_MAP_HEATED_BODY <-> "heated_body"), and the
// empty word for UNSPECIFIED (the default). One rule read from the generated descriptors serves
// every enum in both directions, so the words users type, the choices options accept and the
// words printed never drift from the .proto.
#pragma once

#include <google/protobuf/generated_enum_reflection.h>
#include <string>
#include <string_view>
#include <vector>

namespace ls::cli {

namespace detail {
std::string enumWord(const google::protobuf::EnumDescriptor& type, int number);
int enumNumber(const google::protobuf::EnumDescriptor& type, std::string_view word,
               const std::string& option);
std::vector<std::string> enumWords(const google::protobuf::EnumDescriptor& type);
} // namespace detail

// "png" for FRAME_ENCODING_PNG, "" for UNSPECIFIED, "unknown (17)" for a number the API does not
// define.
template <class Enum> std::string enumWord(Enum value) {
    return detail::enumWord(*google::protobuf::GetEnumDescriptor<Enum>(), int(value));
}

// The value a word names (UNSPECIFIED for ""); throws std::invalid_argument naming `option` and
// listing the words for anything else.
template <class Enum> Enum enumValue(std::string_view word, const std::string& option) {
    return Enum(detail::enumNumber(*google::protobuf::GetEnumDescriptor<Enum>(), word, option));
}

// Every word but UNSPECIFIED's, in .proto order (for CLI::IsMember).
template <class Enum> std::vector<std::string> enumWords() {
    return detail::enumWords(*google::protobuf::GetEnumDescriptor<Enum>());
}

} // namespace ls::cli
