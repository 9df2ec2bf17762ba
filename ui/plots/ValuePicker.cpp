#include "ui/plots/ValuePicker.h"

#include <qwt_picker_machine.h>
#include <qwt_plot.h>

namespace flutter::ui {

ValuePicker::ValuePicker(QWidget* canvas)
    : QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::CrossRubberBand,
                    QwtPicker::AlwaysOn, canvas) {
    setStateMachine(new QwtPickerTrackerMachine());
    setRubberBandPen(QPen(QColor(120, 120, 120), 1.0, Qt::DotLine));
    setTrackerPen(QPen(Qt::black));
}

QString ValuePicker::textAt(const QPointF& p) const {
    auto axisText = [&](int axis, double v) {
        const QString title = plot() ? plot()->axisTitle(axis).text() : QString();
        return QString("%1 = %2")
            .arg(title.isEmpty() ? (axis == QwtPlot::xBottom ? "x" : "y") : title)
            .arg(v, 0, 'g', 4);
    };
    return axisText(QwtPlot::xBottom, p.x()) + ", " + axisText(QwtPlot::yLeft, p.y());
}

QwtText ValuePicker::trackerTextF(const QPointF& position) const {
    QwtText text(textAt(position));
    text.setBackgroundBrush(QBrush(QColor(255, 255, 255, 220)));
    return text;
}

}  // namespace flutter::ui
