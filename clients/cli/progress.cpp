// Terminal progress bar; see progress.h.
#include "progress.h"

#include <cstdio>
#include <unistd.h>

namespace ls::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)), terminal_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()), lastPrint_(start_) {}

std::string formatDuration(double seconds) {
    char text[64];
    if (seconds < 60) {
        std::snprintf(text, sizeof text, "%.1f s", seconds);
    } else if (seconds < 3600) {
        std::snprintf(text, sizeof text, "%d min %02d s", int(seconds) / 60, int(seconds) % 60);
    } else {
        std::snprintf(text, sizeof text, "%d h %02d min", int(seconds) / 3600,
                      (int(seconds) / 60) % 60);
    }
    return text;
}

void Progress::update(double fraction, const std::string& detail) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double sincePrint = std::chrono::duration<double>(now - lastPrint_).count();
    if (!terminal_ && sincePrint < 5.0 && fraction < 1.0) {
        return;
    }
    lastPrint_ = now;
    const std::string eta =
        fraction > 0 ? formatDuration(elapsed * (1.0 - fraction) / fraction) : "?";
    if (terminal_) {
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth + 0.5);
        std::string bar(size_t(filled), '#');
        bar.resize(kWidth, '.');
        std::fprintf(stderr, "\r%s [%s] %5.1f %%  %s  ETA %s   ", label_.c_str(), bar.c_str(),
                     100.0 * fraction, detail.c_str(), eta.c_str());
    } else {
        std::fprintf(stderr, "%s %5.1f %%  %s  ETA %s\n", label_.c_str(), 100.0 * fraction,
                     detail.c_str(), eta.c_str());
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (terminal_) {
        std::fprintf(stderr, "\n");
    }
}

} // namespace ls::cli
