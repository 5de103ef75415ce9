#include "LandscapeDocument.hpp"
#include "io/LandscapeFile.hpp"
#include <algorithm>
#include <chrono>

namespace jamscope {

namespace {

template <class Real>
class States final : public LandscapeStates {
public:
    States(std::shared_ptr<const Landscape<Real>> landscape)
        : landscape_(std::move(landscape)), finished_(landscape_->columns.size()) {
        for (std::size_t j = 0; j < finished_.size(); ++j)
            finished_[j] = landscape_->columns[j].finished;
    }
    Precision precision() const override { return precisionOf<Real>(); }
    bool has(int column, int row) const override {
        return column >= 0 && column < static_cast<int>(finished_.size()) && finished_[column] &&
               row >= 0 && row < landscape_->spec.phiAxis.count &&
               landscape_->cell(column, row).computed;
    }
    Packing<long double> cellPacking(int column, int row) const override {
        return convertPacking<long double>(landscape_->cellPacking(column, row));
    }
    Packing<long double> source() const override {
        return convertPacking<long double>(landscape_->source);
    }

private:
    std::shared_ptr<const Landscape<Real>> landscape_;
    std::vector<char> finished_; ///< the columns finished when the snapshot was taken
};

template <class Real>
class Document final : public LandscapeDocument {
public:
    Document(Landscape<Real> landscape, LandscapeAnalysis analysis)
        : landscape_(std::make_shared<Landscape<Real>>(std::move(landscape))),
          analysis_(std::move(analysis)) {}

    void compute(int threads, const std::atomic<bool>* cancel,
                 const std::function<void(const LandscapeSnapshot&)>& onSnapshot,
                 double interval) override {
        using Clock = std::chrono::steady_clock;
        auto seconds = [](Clock::time_point since) {
            return std::chrono::duration<double>(Clock::now() - since).count();
        };
        auto last = Clock::now();
        double cost = 0;
        // Called one at a time, while the landscape does not change (ComputeSettings).
        auto maybeSnapshot = [&](const Landscape<Real>& now) {
            if (!onSnapshot || seconds(last) < std::max(interval, 3 * cost))
                return;
            const auto start = Clock::now();
            onSnapshot(snapshotOf(now, analyzeLandscape(now)));
            cost = seconds(start);
            last = Clock::now();
        };
        ComputeSettings<Real> settings;
        settings.threads = threads;
        settings.cancel = cancel;
        settings.onColumn = [&](const Landscape<Real>& now, const ColumnResult<Real>&) {
            maybeSnapshot(now);
        };
        settings.onSeam = [&](const Landscape<Real>& now, const SeamResult&) {
            maybeSnapshot(now);
        };
        try {
            computeLandscape(*landscape_, settings);
        } catch (...) {
            analysis_ = analyzeLandscape(*landscape_);
            throw;
        }
        analysis_ = analyzeLandscape(*landscape_);
    }

    void write(const std::string& path) const override {
        writeLandscape(path, *landscape_, analysis_);
    }
    LandscapeSnapshot snapshot() const override { return snapshotOf(*landscape_, analysis_); }
    bool complete() const override { return landscape_->complete(); }
    Precision precision() const override { return precisionOf<Real>(); }

    std::vector<std::string> stopReasons() const override {
        std::vector<std::string> out;
        for (const auto& c : landscape_->columns)
            if (c.finished && !c.stopReason.empty())
                out.push_back("column " + std::to_string(c.index) + ": " + c.stopReason);
        for (const auto& seam : landscape_->seams)
            for (const auto& c : seam.crossings)
                if (!c.stopReason.empty())
                    out.push_back("seam " + std::to_string(seam.index) + ", row " +
                                  std::to_string(c.row) + ": " + c.stopReason);
        return out;
    }

private:
    LandscapeSnapshot snapshotOf(const Landscape<Real>& now, LandscapeAnalysis analysis) const {
        LandscapeSnapshot s;
        s.map = std::make_shared<const LandscapeMap>(makeLandscapeMap(now, std::move(analysis)));
        s.states = std::make_shared<const States<Real>>(landscape_);
        return s;
    }

    std::shared_ptr<Landscape<Real>> landscape_;
    LandscapeAnalysis analysis_;
};

} // namespace

std::unique_ptr<LandscapeDocument> LandscapeDocument::prepare(const LandscapeSpec& spec,
                                                              const Packing<long double>& source,
                                                              Precision precision,
                                                              const std::atomic<bool>* cancel) {
    return withPrecision(precision, [&](auto zero) -> std::unique_ptr<LandscapeDocument> {
        using Real = decltype(zero);
        Landscape<Real> ls = prepareLandscape(spec, convertPacking<Real>(source), cancel);
        LandscapeAnalysis a = analyzeLandscape(ls);
        return std::make_unique<Document<Real>>(std::move(ls), std::move(a));
    });
}

std::unique_ptr<LandscapeDocument> LandscapeDocument::read(const std::string& path) {
    return withPrecision(
        landscapePrecision(path), [&](auto zero) -> std::unique_ptr<LandscapeDocument> {
            using Real = decltype(zero);
            LandscapeFileContents<Real> f = readLandscape<Real>(path);
            return std::make_unique<Document<Real>>(std::move(f.landscape), std::move(f.analysis));
        });
}

} // namespace jamscope
