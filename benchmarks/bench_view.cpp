// jamscope-bench-view: frames per second of the packing view under Xvfb, at N = 256 ... 16384,
// with and without the contact network and motion arrows. Each frame is setFrame + update,
// timed to QOpenGLWidget::frameSwapped (repaint() is coalesced by Qt and is no clock). The median
// frame time is printed beside the mean rate: another process's load stretches some frames, and
// the median stays near what an idle machine gives.
//
// Usage: xvfb-run -a -s "-screen 0 1280x1024x24" build/bin/jamscope-bench-view   (Markdown table)
#include "PackingView.hpp"
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sys/resource.h>
#include <vector>

using namespace jamscope;

namespace {

/// A large frame for the frame rate: a jittered triangular lattice of n ~ nx * ny disks, sheared,
/// with two lattice-neighbour contacts per disk (z = 4, as in a jammed packing), random forces
/// and a random motion field.
FramePtr syntheticFrame(int nx, int ny, std::uint64_t seed) {
    auto f = std::make_shared<Frame>();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const double a = 1.0;
    f->Lx = nx * a;
    f->Ly = ny * a * std::sqrt(3.0) / 2;
    f->gamma = 0.05;
    const int n = nx * ny;
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            const double x = (c + 0.5 * (r % 2)) * a + 0.05 * u(rng);
            const double y = r * a * std::sqrt(3.0) / 2 + 0.05 * u(rng);
            f->x.push_back(x + f->gamma * f->Lx * (y / f->Ly));
            f->y.push_back(y);
            f->diameter.push_back(1.0 + 0.1 * u(rng));
            f->motionX.push_back(u(rng));
            f->motionY.push_back(u(rng));
        }
    f->delta.assign(n, 0.0);
    f->rattler.assign(n, 0);
    f->contactNumber.assign(n, 6);
    f->diskPressure.assign(n, 1e-3);
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            const int i = r * nx + c;
            const int shift = r % 2; // neighbours of an odd row sit to the right
            const int nbr[2][2] = {{c + 1, r}, {c + shift, r + 1}};
            for (const auto& q : nbr) {
                FrameContact k;
                k.i = i;
                const int cc = (q[0] + nx) % nx, rr = q[1] % ny;
                k.j = rr * nx + cc;
                k.n1 = q[0] >= nx ? 1 : (q[0] < 0 ? -1 : 0);
                k.n2 = q[1] >= ny ? 1 : 0;
                const double img = k.n1 * f->Lx + k.n2 * f->gamma * f->Lx;
                k.dx = f->x[k.j] - f->x[i] + img;
                k.dy = f->y[k.j] - f->y[i] + k.n2 * f->Ly;
                k.x0 = f->x[i];
                k.y0 = f->y[i];
                k.force = 0.5 + u(rng);
                f->contacts.push_back(k);
            }
        }
    return f;
}

/// CPU time of the process, all threads (llvmpipe rasterizes in its own threads).
double processCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Result {
    double fps, medianMs, cpuMs;
};

Result measure(PackingView& view, const std::vector<FramePtr>& frames, int count) {
    QSignalSpy swapped(&view, &QOpenGLWidget::frameSwapped);
    auto present = [&](const FramePtr& f) {
        view.setFrame(f);
        const int before = swapped.count();
        view.update();
        while (swapped.count() == before)
            if (!swapped.wait(10000))
                return;
    };
    present(frames[0]); // shaders compiled, buffers allocated
    std::vector<double> ms;
    QElapsedTimer t, frameTimer;
    t.start();
    const double cpu0 = processCpuSeconds();
    for (int k = 0; k < count; ++k) {
        frameTimer.start();
        present(frames[k % frames.size()]);
        ms.push_back(frameTimer.nsecsElapsed() * 1e-6);
    }
    const double cpuMs = (processCpuSeconds() - cpu0) * 1e3 / count;
    std::nth_element(ms.begin(), ms.begin() + count / 2, ms.end());
    return {count / (t.nsecsElapsed() * 1e-9), ms[count / 2], cpuMs};
}

} // namespace

int main(int argc, char** argv) {
    PackingView::setDefaultSurfaceFormat(); // as the app and the tests
    QApplication app(argc, argv);
    PackingView view;
    view.resize(800, 800);
    view.show();
    QApplication::processEvents();
    std::printf(
        "| N | contacts and arrows | fps (800x800) | median frame (ms) | CPU per frame, all "
        "threads (ms) |\n"
        "|---|---|---|---|---|\n");
    for (const int side : {16, 32, 64, 100, 128}) {
        std::vector<FramePtr> frames;
        for (int k = 0; k < 4; ++k)
            frames.push_back(syntheticFrame(side, side, 10 + k));
        for (const bool decorated : {false, true}) {
            view.setShowContacts(decorated);
            view.setShowMotion(decorated);
            view.fitView();
            const Result r = measure(view, frames, side >= 100 ? 60 : 120);
            std::printf("| %d | %s | %.1f | %.1f | %.1f |\n", side * side,
                        decorated ? "shown" : "hidden", r.fps, r.medianMs, r.cpuMs);
            std::fflush(stdout);
        }
    }
    return 0;
}
