#include "HelpMenu.hpp"
#include "protocols/Preset.hpp"
#include <QAction>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QString>
#include <QStringList>
#include <exception>

namespace jamscope {

namespace {

void showText(QMainWindow* window, const QString& name, const QString& title, const QString& html) {
    auto* box = new QMessageBox(QMessageBox::NoIcon, title, html, QMessageBox::Close, window);
    box->setObjectName(name);
    box->setTextFormat(Qt::RichText);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

QString shortcutsHtml(const QMainWindow* window) {
    QString rows;
    for (const QAction* a : window->findChildren<QAction*>()) {
        if (a->shortcut().isEmpty())
            continue;
        rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                         a->text().remove('&').toHtmlEscaped());
    }
    return QObject::tr("<table cellspacing=4>%1</table><p><b>In the packing view:</b> wheel to "
                       "zoom, drag to pan, double click or F to fit, click a disk or a contact to "
                       "inspect it (it is ringed).</p>")
        .arg(rows);
}

QString paperHtml() {
    QString figures;
    for (const auto& name : presetNames()) {
        try {
            const Preset p = loadPreset(name);
            figures += QStringLiteral("<li><i>%1</i>: %2 (Presets menu)</li>")
                           .arg(QString::fromStdString(p.figure).toHtmlEscaped(),
                                QString::fromStdString(p.title).toHtmlEscaped());
        } catch (const std::exception&) {
            // A preset that cannot be read is reported by the Presets menu, not here.
        }
    }
    return QObject::tr(
               "<p><b>Contact network changes in ordered and disordered disk packings</b><br>"
               "P. J. Tuckman, K. VanderWerf, Y. Yuan, S. Zhang, J. Zhang, M. D. Shattuck and "
               "C. S. O'Hern</p>"
               "<p>Frictionless soft disks under quasistatic simple shear and polydispersity "
               "strain, at fixed packing fraction or fixed pressure, and isotropic compression "
               "(Sec. II). Their contact networks change in two ways: <i>jump changes</i> "
               "(a rearrangement: the positions and U or H jump) and <i>point changes</i> (one "
               "contact added or removed with continuous positions: for linear springs the "
               "modulus jumps, for Hertzian ones only its derivative).</p>"
               "<p>The paper's figures in Jamscope:</p><ul>%1</ul>"
               "<p>The project keeps the paper's text in shared/paper/ and, in shared/DESIGN.md, "
               "the conventions and the corrections to its formulas that Jamscope uses.</p>")
        .arg(figures);
}

} // namespace

QString jamscopeVersion() {
    return QStringLiteral(JAMSCOPE_VERSION);
}

void addHelpMenu(QMainWindow* window) {
    QMenu* help = window->menuBar()->addMenu(QObject::tr("&Help"));
    QAction* keys = help->addAction(QObject::tr("&Keyboard shortcuts"));
    keys->setShortcut(QKeySequence::HelpContents);
    QObject::connect(keys, &QAction::triggered, window, [window] {
        showText(window, QStringLiteral("shortcuts"), QObject::tr("Keyboard shortcuts"),
                 shortcutsHtml(window));
    });
    QObject::connect(
        help->addAction(QObject::tr("The &paper")), &QAction::triggered, window, [window] {
            showText(window, QStringLiteral("paper"), QObject::tr("The paper"), paperHtml());
        });
    QObject::connect(
        help->addAction(QObject::tr("&About Jamscope")), &QAction::triggered, window, [window] {
            showText(window, QStringLiteral("about"), QObject::tr("About Jamscope"),
                     QObject::tr("<p><b>Jamscope %1</b></p><p>An explorer for jammed packings of "
                                 "frictionless soft disks under quasistatic deformation: every "
                                 "contact change shown and classified as a point or a jump "
                                 "change.</p><p>Built with Qt %2 (run on %3), VTK, Eigen and "
                                 "HDF5.</p>")
                         .arg(jamscopeVersion(), QStringLiteral(QT_VERSION_STR), qVersion()));
        });
}

} // namespace jamscope
