// The quality suite's report (build tree, quality-report/): per scene a side-by-side PNG
// panel like the paper's figure, a metric table, and the plt convergence plot over spp.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "huygens/image.hpp"
#include "huygens/metrics.hpp"

namespace huygens::quality {

std::filesystem::path reportDir();
void appendLine(const std::filesystem::path& file, const std::string& line);

class SceneReport {
public:
    // `title`: what the table's rows are (size, frames, seeds).
    SceneReport(std::string scene, std::string title) : scene_(std::move(scene)), title_(std::move(title)) {}
    void add(const std::string& name, Image image, const Image& reference);
    void addRow(const std::string& name, const metrics::Scores& scores) { rows_.emplace_back(name, scores); }
    void addPanel(const std::string& name, Image image) { panels_.emplace_back(name, std::move(image)); }
    // One seed's scores of a run, listed under the table (the spread behind the floors).
    void addSeed(const std::string& name, std::uint32_t seed, const metrics::Scores& scores) {
        seeds_.push_back({name, seed, scores});
    }
    void addReference(Image reference) { panels_.emplace_back("reference", std::move(reference)); }
    void addConvergence(int spp, const metrics::Scores& scores) { convergence_.emplace_back(spp, scores); }
    metrics::Scores scores(const std::string& name) const;
    const std::vector<std::pair<std::string, metrics::Scores>>& rows() const { return rows_; }
    // <scene>-panel.png, <scene>.md (table), <scene>-convergence.png.
    void write(const std::filesystem::path& dir) const;

private:
    std::string scene_, title_;
    std::vector<std::pair<std::string, Image>> panels_;
    std::vector<std::pair<std::string, metrics::Scores>> rows_;
    std::vector<std::pair<int, metrics::Scores>> convergence_;
    struct SeedRow {
        std::string name;
        std::uint32_t seed;
        metrics::Scores scores;
    };
    std::vector<SeedRow> seeds_;
};

}  // namespace huygens::quality
