// `huygens compare`: PSNR, SSIM and RMAE of an EXR against a reference (docs/metrics.md).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "huygens/error.hpp"
#include "huygens/image.hpp"
#include "huygens/metrics.hpp"

namespace huygens::cli {

namespace {

struct CompareArgs {
    std::string image;
    std::string reference;
    bool json = false;
    std::vector<int> region;  // x, y, width, height; empty: the whole image
};

// JSON has no infinity: identical images give "psnr": null.
std::string jsonNumber(double value) {
    if (!std::isfinite(value)) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// `region` of `image`, the file named in the error where it does not fit.
Image cropped(const Image& image, const std::vector<int>& region, const std::string& name) {
    try {
        return cropImage(image, region[0], region[1], region[2], region[3]);
    } catch (const InputError& e) {
        throw InputError(name + ": " + e.what() + " (--region)");
    }
}

int runCompare(const CompareArgs& args) {
    Image image = readExr(args.image);
    Image reference = readExr(args.reference);
    if (!args.region.empty()) {
        image = cropped(image, args.region, args.image);
        reference = cropped(reference, args.region, args.reference);
    }
    metrics::Scores scores{};
    double scale = 1.0;
    try {
        scores = metrics::compare(image, reference);
        scale = metrics::normalizationScale(reference);
    } catch (const InputError& e) {
        // The library says "image"/"reference"; the user wants the file names.
        throw InputError(args.image + " vs " + args.reference + ": " + e.what());
    }
    if (args.json) {
        std::printf("{\"psnr\": %s, \"ssim\": %s, \"rmae\": %s, \"mean_ratio\": %s}\n", jsonNumber(scores.psnr).c_str(),
                    jsonNumber(scores.ssim).c_str(), jsonNumber(scores.rmae).c_str(),
                    jsonNumber(scores.meanRatio).c_str());
        return 0;
    }
    if (!args.region.empty()) std::printf("region at %d,%d: ", args.region[0], args.region[1]);
    std::printf("%s vs %s (%dx%d, PSNR/SSIM on RGB / %.6g clamped to [0, 1])\n", args.image.c_str(),
                args.reference.c_str(), image.width, image.height, scale);
    std::printf("  PSNR  %.3f dB\n  SSIM  %.6f\n  RMAE  %.6g\n  mean ratio  %.6g\n", scores.psnr, scores.ssim,
                scores.rmae, scores.meanRatio);
    return 0;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
    auto args = std::make_shared<CompareArgs>();
    CLI::App* cmd = app.add_subcommand("compare", "PSNR, SSIM and RMAE of an EXR against a reference EXR");
    cmd->add_option("image", args->image, "EXR to score (first layer's R, G, B)")->required();
    cmd->add_option("reference", args->reference, "Reference EXR of the same size")->required();
    cmd->add_option("--region", args->region,
                    "Score only this rectangle of both images: X,Y,WIDTH,HEIGHT in pixels from the top left")
        ->delimiter(',')
        ->expected(4);
    cmd->add_flag("--json", args->json, "Print {\"psnr\":..,\"ssim\":..,\"rmae\":..} instead of a table");
    return [cmd, args]() -> int { return cmd->parsed() ? runCompare(*args) : 0; };
}

}  // namespace huygens::cli
