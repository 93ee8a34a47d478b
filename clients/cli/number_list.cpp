// Number-list option parsing; see number_list.h.
#include "number_list.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ls::cli {

namespace {

// Up to `limit` numbers; the item after them goes to `trailing` when given, else it is an error
// left for the caller's count check.
std::vector<float> parseItems(const std::string& text, const std::string& option, size_t limit,
                              std::string* trailing) {
    std::vector<float> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (values.size() == limit && trailing) {
            *trailing = item;
            break;
        }
        try {
            size_t used = 0;
            values.push_back(std::stof(item, &used));
            if (used != item.size() || !std::isfinite(values.back())) {
                throw std::invalid_argument(item);
            }
        } catch (const std::exception&) {
            throw std::runtime_error(option + ": '" + item + "' is not a finite number");
        }
    }
    return values;
}

} // namespace

std::vector<float> numberList(const std::string& text, const std::string& option, size_t count,
                              std::string* trailing) {
    std::vector<float> values = parseItems(text, option, count, trailing);
    if (values.size() != count) {
        throw std::runtime_error(option + ": expected " + std::to_string(count) + " numbers, got " +
                                 std::to_string(values.size()));
    }
    return values;
}

std::vector<float> numberList(const std::string& text, const std::string& option,
                              std::initializer_list<size_t> counts) {
    std::vector<float> values =
        parseItems(text, option, std::numeric_limits<size_t>::max(), nullptr);
    if (std::find(counts.begin(), counts.end(), values.size()) == counts.end()) {
        std::string expected;
        for (size_t c : counts) {
            expected += (expected.empty() ? "" : " or ") + std::to_string(c);
        }
        throw std::runtime_error(option + ": expected " + expected + " numbers, got " +
                                 std::to_string(values.size()));
    }
    return values;
}

ImageSize imageSize(const std::string& text, const std::string& option) {
    const auto x = text.find('x');
    try {
        size_t usedW = 0, usedH = 0;
        const std::string w = text.substr(0, x), h = text.substr(x + 1);
        const ImageSize size{std::stoi(w, &usedW), std::stoi(h, &usedH)};
        if (x == std::string::npos || usedW != w.size() || usedH != h.size() || size.width < 1 ||
            size.height < 1 || size.width > 16384 || size.height > 16384) {
            throw std::invalid_argument(text);
        }
        return size;
    } catch (const std::exception&) {
        throw std::runtime_error(option +
                                 ": expected WIDTHxHEIGHT in pixels (1 to 16384 each), "
                                 "got '" +
                                 text + "'");
    }
}

} // namespace ls::cli
