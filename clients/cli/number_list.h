// Parsing of the comma-separated number lists and WxH sizes that command-line options take
// (--sphere x,y,z,r, --box cx,cy,cz,hx,hy,hz, --preview 512x512), with errors naming the option.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

namespace ls::cli {

// Exactly `count` finite numbers; with `trailing`, one more item after them is allowed and stored
// there (e.g. a disc's side). Throws std::runtime_error naming the option otherwise.
std::vector<float> numberList(const std::string& text, const std::string& option, size_t count,
                              std::string* trailing = nullptr);

// Finite numbers, as many as one of `counts` (e.g. {6, 12}).
std::vector<float> numberList(const std::string& text, const std::string& option,
                              std::initializer_list<size_t> counts);

struct ImageSize {
    int width = 0, height = 0; // pixels
};

// "WxH" in pixels, each in [1, 16384].
ImageSize imageSize(const std::string& text, const std::string& option);

} // namespace ls::cli
