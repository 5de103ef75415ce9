#pragma once
// The two guided demos: run a preset step by step up to its first contact change, pause, show the
// states on either side of it overlaid, and explain what is seen.
#include <QString>

namespace jamscope {

struct Demo {
    QString preset;
    QString title;
    QString explanation; ///< HTML, shown in the guide once the change is reached
};

Demo pointChangeDemo();
Demo jumpChangeDemo();

} // namespace jamscope
