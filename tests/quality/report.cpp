#include "quality/report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace huygens::quality {

namespace fs = std::filesystem;

fs::path reportDir() {
    const fs::path dir = HUYGENS_REPORT_DIR;
    fs::create_directories(dir);
    return dir;
}

void appendLine(const fs::path& file, const std::string& line) { std::ofstream(file, std::ios::app) << line << "\n"; }

void SceneReport::add(const std::string& name, Image image, const Image& reference) {
    rows_.emplace_back(name, metrics::compare(image, reference));
    panels_.emplace_back(name, std::move(image));
}

metrics::Scores SceneReport::scores(const std::string& name) const {
    for (const auto& [n, s] : rows_)
        if (n == name) return s;
    throw std::out_of_range("no report row " + name);
}

namespace {

// The panels side by side, 4 px apart, as one RGBA image (the PNG writer tone-maps it).
Image sideBySide(const std::vector<std::pair<std::string, Image>>& panels) {
    constexpr int kGap = 4;
    Image out;
    out.height = panels.front().second.height;
    for (const auto& [name, image] : panels) out.width += image.width + kGap;
    out.width -= kGap;
    ImageLayer layer;
    layer.channelNames = {"R", "G", "B", "A"};
    layer.pixels.assign(std::size_t(out.width) * out.height * 4, 0.0f);
    int x0 = 0;
    for (const auto& [name, image] : panels) {
        const ImageLayer& src = image.layers.front();
        const std::size_t channels = src.channelNames.size();
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                for (std::size_t c = 0; c < 3; ++c)
                    layer.pixels[(std::size_t(y) * out.width + x0 + x) * 4 + c] =
                        src.pixels[(std::size_t(y) * image.width + x) * channels + c];
        x0 += image.width + kGap;
    }
    for (std::size_t i = 3; i < layer.pixels.size(); i += 4) layer.pixels[i] = 1.0f;
    out.layers.push_back(std::move(layer));
    return out;
}

// RMAE and 1 − SSIM of plt over spp on log axes, like the paper's convergence figure.
void plotConvergence(const fs::path& file, const std::string& scene,
                     const std::vector<std::pair<int, metrics::Scores>>& points) {
    constexpr int kW = 640, kH = 400, kMargin = 60;
    cv::Mat plot(kH, kW, CV_8UC3, cv::Scalar(255, 255, 255));
    auto series = [&](auto value, cv::Scalar colour, const char* label, int row) {
        double lo = 1e30, hi = -1e30;
        for (const auto& [spp, s] : points) {
            lo = std::min(lo, std::log(value(s)));
            hi = std::max(hi, std::log(value(s)));
        }
        if (hi - lo < 1e-6) hi = lo + 1.0;
        const double sppMax = std::log(double(points.back().first));
        cv::Point last;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double fx = sppMax > 0 ? std::log(double(points[i].first)) / sppMax : 0.0;
            const double fy = (std::log(value(points[i].second)) - lo) / (hi - lo);
            const cv::Point p(kMargin + int(fx * (kW - 2 * kMargin)), kH - kMargin - int(fy * (kH - 2 * kMargin)));
            cv::circle(plot, p, 3, colour, cv::FILLED);
            if (i > 0) cv::line(plot, last, p, colour, 2);
            last = p;
        }
        char text[96];
        std::snprintf(text, sizeof(text), "%s: %.3g at 1 spp -> %.3g at %d spp", label, value(points.front().second),
                      value(points.back().second), points.back().first);
        cv::putText(plot, text, {kMargin, 24 + 20 * row}, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1);
    };
    series([](const metrics::Scores& s) { return s.rmae; }, cv::Scalar(200, 60, 20), "RMAE", 0);
    series([](const metrics::Scores& s) { return std::max(1.0 - s.ssim, 1e-9); }, cv::Scalar(20, 120, 20), "1 - SSIM",
           1);
    cv::rectangle(plot, {kMargin, kMargin}, {kW - kMargin, kH - kMargin}, cv::Scalar(0, 0, 0), 1);
    cv::putText(plot, scene + ": plt, log error over log spp (1, 2, 4, 8)", {kMargin, kH - 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1);
    cv::imwrite(file.string(), plot);
}

}  // namespace

void SceneReport::write(const fs::path& dir) const {
    writePngPreview(dir / (scene_ + "-panel.png"), sideBySide(panels_));
    std::ofstream table(dir / (scene_ + ".md"));
    table << "# " << scene_ << " (" << title_ << ")\n\n";
    table << "Panel left to right:";
    for (const auto& [name, image] : panels_) table << " " << name << ";";
    table << "\n\n| run | PSNR (dB) | SSIM | RMAE | mean ratio |\n|---|---|---|---|---|\n";
    char line[160];
    for (const auto& [name, s] : rows_) {
        std::snprintf(line, sizeof(line), "| %s | %.3f | %.5f | %.4f | %.4f |\n", name.c_str(), s.psnr, s.ssim, s.rmae,
                      s.meanRatio);
        table << line;
    }
    if (!seeds_.empty()) {
        table << "\n## per seed\n\n| run | seed | PSNR (dB) | SSIM | RMAE |\n|---|---|---|---|---|\n";
        for (const SeedRow& r : seeds_) {
            std::snprintf(line, sizeof(line), "| %s | %u | %.3f | %.5f | %.4f |\n", r.name.c_str(), r.seed,
                          r.scores.psnr, r.scores.ssim, r.scores.rmae);
            table << line;
        }
    }
    if (convergence_.empty()) return;
    table << "\n## plt convergence\n\n| spp | PSNR | SSIM | RMAE |\n|---|---|---|---|\n";
    for (const auto& [spp, s] : convergence_) {
        std::snprintf(line, sizeof(line), "| %d | %.3f | %.5f | %.4f |\n", spp, s.psnr, s.ssim, s.rmae);
        table << line;
    }
    plotConvergence(dir / (scene_ + "-convergence.png"), scene_, convergence_);
}

}  // namespace huygens::quality
