#pragma once
// A landscape open in the app: the landscape in the precision it was computed in (core/landscape),
// and what the app does with it: prepare it around a packing, compute (or resume) its columns and
// seams, read and write its file, and hand out immutable snapshots. Every operation here runs in
// the landscape's own thread (LandscapeJob), never in the GUI thread.
//
// A snapshot is the map the view draws (widgets/landscape/LandscapeMap.hpp) and the exact packings
// of its cells. While the landscape is being computed a snapshot shares the landscape with the
// computation and reads only the columns that were finished when it was taken: a finished column
// is never written again, so the GUI reads it while the other columns are computed.
#include "LandscapeScene.hpp"
#include "Real.hpp"
#include "packing/Packing.hpp"
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace jamscope {

/// The exact packings of the cells of a snapshot.
class LandscapeStates {
public:
    virtual ~LandscapeStates() = default;
    virtual Precision precision() const = 0;
    /// Whether the cell's column was finished when the snapshot was taken.
    virtual bool has(int column, int row) const = 0;
    /// The cell's minimized packing (landscape/Landscape.hpp, cellPacking), in extended precision
    /// (exact for a landscape computed in double). Only for cells that has().
    virtual Packing<long double> cellPacking(int column, int row) const = 0;
    /// The packing the landscape was computed around.
    virtual Packing<long double> source() const = 0;
};

struct LandscapeSnapshot {
    LandscapeMapPtr map;
    std::shared_ptr<const LandscapeStates> states;
    LandscapeScenePtr scene; ///< what the view draws of the map (built by LandscapeJob)
};

class LandscapeDocument {
public:
    virtual ~LandscapeDocument() = default;

    /// The chain of a new landscape around source (landscape/Landscape.hpp, prepareLandscape),
    /// computed in the given precision. BadInput, or Cancelled when cancel is set.
    static std::unique_ptr<LandscapeDocument> prepare(const LandscapeSpec& spec,
                                                      const Packing<long double>& source,
                                                      Precision precision,
                                                      const std::atomic<bool>* cancel);
    /// Reads a landscape file (io/LandscapeFile.hpp); BadInput naming what is wrong.
    static std::unique_ptr<LandscapeDocument> read(const std::string& path);

    /// Computes every unfinished column and seam on `threads` threads; onSnapshot gets a snapshot
    /// at most every `interval` seconds while it runs, and no more often than three times the
    /// time the last one took (snapshots are taken by a computing thread while the others wait
    /// to store their results, so they cost at most a quarter of one thread). One call at a time.
    /// Returns when all are finished or cancel is set.
    virtual void compute(int threads, const std::atomic<bool>* cancel,
                         const std::function<void(const LandscapeSnapshot&)>& onSnapshot,
                         double interval) = 0;
    /// Writes the landscape and its analysis atomically; IoError.
    virtual void write(const std::string& path) const = 0;
    virtual LandscapeSnapshot snapshot() const = 0;
    virtual bool complete() const = 0;
    virtual Precision precision() const = 0;
    /// The columns and seam crossings that stopped early, and why.
    virtual std::vector<std::string> stopReasons() const = 0;
};

} // namespace jamscope
