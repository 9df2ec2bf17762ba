#pragma once
// The ProgressCallback of a background job (AnalysisRunner, ReportExportJob): it posts the
// fraction and message to the receiver's progress(double, QString) signal on the receiver's
// thread (queued, the worker never waits) and returns false once `cancel` is set, so the
// core throws Cancelled.
#include "core/numerics/SolverStatus.h"

#include <QPointer>
#include <QString>
#include <atomic>
#include <memory>

namespace flutter::ui {

template <class Receiver>
ProgressCallback queuedProgress(Receiver* receiver, std::shared_ptr<std::atomic<bool>> cancel) {
    QPointer<Receiver> self(receiver);
    return [cancel, self](double f, const std::string& m) {
        if (self)
            QMetaObject::invokeMethod(
                self,
                [self, f, msg = QString::fromStdString(m)] {
                    if (self) emit self->progress(f, msg);
                },
                Qt::QueuedConnection);
        return !cancel->load();
    };
}

}  // namespace flutter::ui
