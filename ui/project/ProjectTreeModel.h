#pragma once
// The project tree: materials; specimens -> static tests, calibrations, vibration
// tests, test series -> runs; airfoil frames. Built from a ProjectSnapshot; entities flagged
// "assumed" or "simulated" carry the flag in their label, tooltip and colour.
#include "ui/project/ProjectSnapshot.h"

#include <QStandardItemModel>

namespace flutter::ui {

enum class NodeKind {
    Group,  // a folder such as "Materials" or "Static tests"
    Material,
    Specimen,
    StaticTest,
    Calibration,
    VibrationTest,
    TestSeries,
    Run,
    AirfoilFrame,
    StrainGauge,
};

class ProjectTreeModel : public QStandardItemModel {
    Q_OBJECT
public:
    enum Role {
        KindRole = Qt::UserRole + 1,  // NodeKind as int
        IdRole,                       // qint64 database id (entities only)
        ProvenanceRole,               // QString, "" / "assumed" / "simulated"
        PropertiesRole,               // QVariantList of QStringList{name, value}
        NameRole,                     // the label without the provenance flag
    };

    explicit ProjectTreeModel(QObject* parent = nullptr);

    void setSnapshot(const ProjectSnapshot& snapshot);  // replaces the whole tree

    static NodeKind kind(const QModelIndex& index);
    static qint64 id(const QModelIndex& index);
    // The index of the entity (kind, id), or an invalid index.
    QModelIndex find(NodeKind kind, qint64 id) const;
    // Sets an entity's display name (keeps the provenance flag); used by undoable edits.
    void setName(const QModelIndex& index, const QString& name);
    static QString name(const QModelIndex& index);
};

}  // namespace flutter::ui
