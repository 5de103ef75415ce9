#include "DemoGuide.hpp"
#include <QObject>

namespace jamscope {

Demo pointChangeDemo() {
    return {
        QStringLiteral("point"), QObject::tr("A point change"),
        QObject::tr("<h3>A point change</h3>"
                    "<p>Eight disks at fixed pressure p = 10<sup>-4</sup>; the polydispersity "
                    "&eta; grows step by step. A new contact has just formed (green): the packing "
                    "went from isostatic to hyperstatic.</p>"
                    "<p><b>Look at the disks:</b> the dashed outlines (the state before) and the "
                    "filled disks (after) coincide. The positions are <i>continuous</i> across a "
                    "point change; only the arrows, the direction of motion dr/d&eta;, turn.</p>"
                    "<p><b>Look at the plots:</b> the enthalpy H and its slope dH/d&eta; are "
                    "continuous; the modulus G<sub>&eta;</sub> jumps, because for linear springs "
                    "(&alpha; = 2) a contact of zero overlap still has a finite stiffness. With "
                    "Hertzian springs (&alpha; = 5/2) G itself would be continuous and only "
                    "dG/d&eta; would jump.</p>"
                    "<p>Press <b>Step</b> (&rarr;) to go on: a little later another contact breaks "
                    "and the packing is isostatic again. At lower pressure the two changes come "
                    "closer; at p = 0 they coincide.</p>")};
}

Demo jumpChangeDemo() {
    return {
        QStringLiteral("jump"), QObject::tr("A jump change"),
        QObject::tr("<h3>A jump change</h3>"
                    "<p>Six disks at fixed pressure p = 10<sup>-4</sup>; the polydispersity "
                    "&eta; grows step by step. The packing has just <i>rearranged</i>: one contact "
                    "was removed (red) and another added (green).</p>"
                    "<p><b>Look at the disks:</b> the dashed outlines (before) and the filled "
                    "disks (after) no longer coincide. The enthalpy barrier that held the old "
                    "contact network vanished, and the disks moved a finite distance to a deeper "
                    "minimum: positions are <i>discontinuous</i> in strain.</p>"
                    "<p><b>Look at the plots:</b> H itself drops at the change, and so do its "
                    "derivatives. Reversing the strain now would not retrace the path.</p>")};
}

} // namespace jamscope
