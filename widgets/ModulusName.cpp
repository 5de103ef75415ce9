#include "ModulusName.hpp"
#include <QObject>

namespace jamscope {

namespace {

QString strainLetter(Protocol p) {
    return p == Protocol::Shear ? QStringLiteral("γ") : QStringLiteral("η");
}

} // namespace

QString energySymbol(Ensemble ensemble) {
    return ensemble == Ensemble::FixedPressure ? QStringLiteral("H") : QStringLiteral("U");
}

ModulusName modulusName(Protocol protocol, Ensemble ensemble) {
    const QString affine =
        QObject::tr(" The affine value is the same derivative with the disks carried affinely, "
                    "without relaxing.");
    if (protocol == Protocol::Compression)
        return {QStringLiteral("B"), QObject::tr("along the compression path"),
                QStringLiteral("φ dp/dφ = A d²U/dA²"),
                QObject::tr("The bulk modulus B = φ dp/dφ = A d²U/dA² along the quasistatic "
                            "compression path (disks relaxed at each φ).") +
                    affine};
    const QString q = strainLetter(protocol);
    const QString e = energySymbol(ensemble);
    ModulusName m;
    m.symbol = QStringLiteral("G_") + q;
    m.definition = QStringLiteral("(1/A) d²") + e + QStringLiteral("/d") + q + QStringLiteral("²");
    const bool fixedP = ensemble == Ensemble::FixedPressure;
    m.path = fixedP ? QObject::tr("along the fixed-p path") : QObject::tr("at fixed φ");
    m.details = m.symbol + QStringLiteral(" = ") + m.definition + QStringLiteral(", ");
    if (fixedP)
        m.details += QObject::tr("with H = U + p_t A, the second derivative along the quasistatic "
                                 "path at fixed pressure: the disks and the box area relax at "
                                 "each %1. It is not the fixed-box modulus that "
                                 "`jamscope-cli measure` reports, and it may be negative in a "
                                 "stable state.")
                         .arg(q);
    else if (protocol == Protocol::Shear)
        m.details += QObject::tr("the second derivative along the quasistatic path at fixed φ: "
                                 "the box is fixed and the disks relax at each γ (the "
                                 "shear_modulus of `jamscope-cli measure`).");
    else
        m.details += QObject::tr("the second derivative along the quasistatic path at fixed φ: "
                                 "the box is rescaled with η to keep φ and the disks relax.");
    if (protocol == Protocol::Shear)
        m.details += QObject::tr(" In a box with Lx ≠ Ly it is (Lx/Ly)² times the conventional "
                                 "shear modulus.");
    else
        m.details += QObject::tr(" η sets the diameters: it is a control parameter, not a degree "
                                 "of freedom of the packing.");
    m.details += affine;
    return m;
}

} // namespace jamscope
