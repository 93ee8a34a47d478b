// Words for the API's enums; see enum_words.h.
#include "enum_words.h"

#include <cctype>
#include <google/protobuf/descriptor.h>
#include <stdexcept>

namespace ls::cli::detail {

namespace {

constexpr std::string_view kUnspecified = "UNSPECIFIED";

// "FRAME_ENCODING_": the name of value 0 (<ENUM>_UNSPECIFIED) without "UNSPECIFIED".
std::string prefixOf(const google::protobuf::EnumDescriptor& type) {
    const std::string& zero = type.FindValueByNumber(0)->name();
    return zero.substr(0, zero.size() - kUnspecified.size());
}

} // namespace

std::string enumWord(const google::protobuf::EnumDescriptor& type, int number) {
    const google::protobuf::EnumValueDescriptor* value = type.FindValueByNumber(number);
    if (!value) {
        return "unknown (" + std::to_string(number) + ")";
    }
    if (number == 0) {
        return "";
    }
    std::string word = value->name().substr(prefixOf(type).size());
    for (char& c : word) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    return word;
}

int enumNumber(const google::protobuf::EnumDescriptor& type, std::string_view word,
               const std::string& option) {
    if (word.empty()) {
        return 0;
    }
    std::string words;
    for (int i = 0; i < type.value_count(); ++i) {
        const int number = type.value(i)->number();
        if (number == 0) {
            continue;
        }
        const std::string w = enumWord(type, number);
        if (w == word) {
            return number;
        }
        words += (words.empty() ? "" : ", ") + w;
    }
    throw std::invalid_argument(option + ": '" + std::string(word) + "' is not one of " + words);
}

std::vector<std::string> enumWords(const google::protobuf::EnumDescriptor& type) {
    std::vector<std::string> words;
    for (int i = 0; i < type.value_count(); ++i) {
        if (type.value(i)->number() != 0) {
            words.push_back(enumWord(type, type.value(i)->number()));
        }
    }
    return words;
}

} // namespace ls::cli::detail
