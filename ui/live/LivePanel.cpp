#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "db/Database.h"
#include "db/SpecimenRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/live/LivePanelState.h"
#include "ui/plots/PlotBuilder.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSysInfo>
#include <QTimer>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

namespace flutter::ui {

LivePanel::LivePanel(DatabaseSession* session, QWidget* parent)
    : QWidget(parent), s_(std::make_unique<State>()), session_(session) {
    setObjectName("livePanel");
    buildControls();
    buildScope();
    timer_ = new QTimer(this);
    timer_->setInterval(kRepaintIntervalMs);
    connect(timer_, &QTimer::timeout, this, &LivePanel::tick);
    if (session_) connect(session_, &DatabaseSession::opened, this, [this] { refreshSpecimens(); });
    setBench(QSysInfo::machineHostName());
    refreshSpecimens();
    updateButtons();
}

LivePanel::~LivePanel() {
    timer_->stop();
    if (s_->recorder) s_->recorder->stop();
    if (s_->onsetJob) {  // its own connection reads the file: let it finish before it goes
        s_->onsetJob->disconnect(this);
        s_->onsetJob->waitForFinished();
    }
}

void LivePanel::buildControls() {
    auto* form = new QFormLayout;
    bench_ = new QLineEdit;
    bench_->setObjectName("liveBench");
    source_ = new QComboBox;
    source_->setObjectName("liveSource");
    source_->setEditable(true);
    source_->addItems({"demo", "simulated", "sigrok:rigol-ds:conn=tcp-raw/ADDRESS/5555",
                       "sigrok:hantek-6xxx", "file:run.csv"});
    map_ = new QLineEdit("bending=A0,torsion=A1");
    map_->setObjectName("liveMap");
    map_->setToolTip("Channel map of a sigrok device, NAME=CHANNEL,... (demo: A0-A4).");
    rate_ = new QDoubleSpinBox;
    rate_->setObjectName("liveRate");
    rate_->setRange(0, 1e9);
    rate_->setDecimals(0);
    rate_->setSuffix(" Hz");
    rate_->setValue(2000);
    specimen_ = new QComboBox;
    specimen_->setObjectName("liveSpecimen");
    form->addRow("Bench", bench_);
    form->addRow("Source", source_);
    form->addRow("Channels", map_);
    form->addRow("Sample rate", rate_);
    form->addRow("Specimen", specimen_);
    buildRunControls(form);
    connect(bench_, &QLineEdit::editingFinished, this, [this] { setBench(bench_->text()); });

    auto* buttons = new QHBoxLayout;
    zeroButton_ = new QPushButton("Zero");
    startButton_ = new QPushButton("Start");
    recordButton_ = new QPushButton("Record");
    stopButton_ = new QPushButton("Stop");
    zeroButton_->setToolTip("Wind-off zero: the mean of the last second of each channel.");
    startButton_->setObjectName("liveStart");
    zeroButton_->setObjectName("liveZero");
    recordButton_->setObjectName("liveRecord");
    stopButton_->setObjectName("liveStop");
    for (auto* b : {startButton_, zeroButton_, recordButton_, stopButton_}) buttons->addWidget(b);
    connect(startButton_, &QPushButton::clicked, this, &LivePanel::start);
    connect(zeroButton_, &QPushButton::clicked, this, &LivePanel::zero);
    connect(recordButton_, &QPushButton::clicked, this, &LivePanel::record);
    connect(stopButton_, &QPushButton::clicked, this, &LivePanel::stop);

    readouts_ = new QLabel;
    readouts_->setObjectName("liveReadouts");
    readouts_->setTextFormat(Qt::PlainText);
    readouts_->setWordWrap(true);
    counter_ = new QLabel("dropped samples: 0");
    counter_->setObjectName("liveDropped");
    status_ = new QLabel;
    status_->setObjectName("liveStatus");
    status_->setWordWrap(true);
    damping_ = new QLabel("Damping estimate: starts with Record");
    damping_->setObjectName("liveDamping");
    damping_->setTextFormat(Qt::PlainText);
    damping_->setWordWrap(true);
    margin_ = new QLabel("Flutter margin: the series is analysed at Record");
    margin_->setObjectName("liveMargin");
    margin_->setTextFormat(Qt::PlainText);
    margin_->setWordWrap(true);
    margin_->setMargin(2);

    auto* controls = new QWidget;  // a narrow column: the scope takes the rest
    controls->setMaximumWidth(440);
    auto* left = new QVBoxLayout(controls);
    left->setContentsMargins(0, 0, 0, 0);
    left->addLayout(form);
    left->addLayout(buttons);
    left->addWidget(readouts_);
    left->addWidget(counter_);
    left->addWidget(damping_);
    left->addWidget(margin_);
    left->addWidget(status_);
    left->addStretch();
    auto* top = new QHBoxLayout(this);
    top->addWidget(controls, 0);
}

void LivePanel::buildScope() {
    auto curve = [](QwtPlot* plot, const QString& title, QColor color, int axis) {
        auto* c = new QwtPlotCurve(title);
        c->setPen(color, 1.0);
        c->setYAxis(axis);
        c->setPaintAttribute(QwtPlotCurve::FilterPoints, true);
        c->attach(plot);
        return c;
    };
    outputPlot_ = new QwtPlot;
    outputPlot_->setObjectName("liveOutputScope");
    outputPlot_->setAxisTitle(QwtPlot::xBottom, "time [s]");
    outputPlot_->setAxisTitle(QwtPlot::yLeft, "bridge output [V]");
    outputPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    bendingCurve_ = curve(outputPlot_, "bending", QColor(31, 119, 180), QwtPlot::yLeft);
    torsionCurve_ = curve(outputPlot_, "torsion", QColor(214, 39, 40), QwtPlot::yLeft);
    physicalPlot_ = new QwtPlot;
    physicalPlot_->setObjectName("livePhysicalScope");
    physicalPlot_->setAxisTitle(QwtPlot::xBottom, "time [s]");
    physicalPlot_->setAxisTitle(QwtPlot::yLeft, "tip deflection [mm]");
    physicalPlot_->enableAxis(QwtPlot::yRight);
    physicalPlot_->setAxisTitle(QwtPlot::yRight, "tip twist [deg]");
    physicalPlot_->insertLegend(new QwtLegend, QwtPlot::TopLegend);
    deflectionCurve_ = curve(physicalPlot_, "tip deflection", QColor(31, 119, 180), QwtPlot::yLeft);
    twistCurve_ = curve(physicalPlot_, "tip twist", QColor(214, 39, 40), QwtPlot::yRight);
    for (auto* p : {outputPlot_, physicalPlot_}) {
        p->setAutoReplot(false);
        p->setMinimumSize(360, 180);
        for (int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight})
            setPointDecimalTickLabels(*p, axis);  // "1000", "0.5" as the readouts write them
    }
    auto* scope = new QVBoxLayout;
    scope->addWidget(outputPlot_, 1);
    scope->addWidget(physicalPlot_, 1);
    static_cast<QHBoxLayout*>(layout())->addLayout(scope, 1);
}

void LivePanel::setBench(const QString& bench) {
    bench_->setText(bench);
    QSettings st;
    st.beginGroup("live/benches/" + bench);
    if (st.contains("source"))
        setSource(st.value("source").toString(), st.value("map").toString(),
                  st.value("rate").toDouble());
}

QString LivePanel::bench() const { return bench_->text(); }

void LivePanel::saveBench() const {
    QSettings st;
    st.beginGroup("live/benches/" + bench());
    st.setValue("source", source_->currentText());
    st.setValue("map", map_->text());
    st.setValue("rate", rate_->value());
}

void LivePanel::setSource(const QString& source, const QString& map, double rateHz) {
    source_->setCurrentText(source);
    map_->setText(map);
    rate_->setValue(rateHz);
}

void LivePanel::setSpecimen(const QString& code) { specimen_->setCurrentText(code); }

void LivePanel::refreshSpecimens() {
    const QString current = specimen_->currentText();
    specimen_->clear();
    if (!session_ || !session_->isOpen()) return;
    for (const auto& s : db::SpecimenRepository(session_->database().connection()).all())
        specimen_->addItem(QString::fromStdString(s.code));
    if (!current.isEmpty()) specimen_->setCurrentText(current);
}

bool LivePanel::running() const { return s_->recorder && !s_->recorder->finished(); }
bool LivePanel::recording() const { return s_->recording; }
bool LivePanel::zeroed() const { return s_->zeroBending.has_value(); }
QString LivePanel::readoutText() const { return readouts_->text(); }
QString LivePanel::statusText() const { return status_->text(); }

void LivePanel::setStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? "color: #b00020;" : "");
}

void LivePanel::updateButtons() {
    const bool on = running();
    const bool busy = on || s_->starting;  // starting: the source is being made
    startButton_->setEnabled(!busy);
    zeroButton_->setEnabled(on && !recording());
    recordButton_->setEnabled(on && !recording() && session_ && session_->isOpen());
    stopButton_->setEnabled(on);
    for (QWidget* w :
         std::initializer_list<QWidget*>{source_, map_, rate_, bench_, specimen_, series_,
                                         velocity_, rootAngle_, duration_, gust_, tap_})
        w->setEnabled(!busy);
    gustRms_->setEnabled(!busy && gust_->isChecked());
    tapImpulse_->setEnabled(!busy && tap_->isChecked());
    tapTime_->setEnabled(!busy && tap_->isChecked());
}

}  // namespace flutter::ui

#endif
