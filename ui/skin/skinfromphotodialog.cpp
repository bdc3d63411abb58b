#include "skinfromphotodialog.h"
#include "displaycolour.h"
#include "errortext.h"

#include "designloader.h"
#include "previewcontroller.h"

#include <skinscreen/colorimetry/color.h>

#include <QLocale>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QRadioButton>
#include <QUuid>
#include <QVBoxLayout>

namespace skinscreen::ui {

// The photo, fitted to the widget; a click or a drag reports a box in photo pixels.
class PhotoPickView : public QWidget {
    Q_OBJECT
public:
    explicit PhotoPickView(QWidget* parent) : QWidget(parent) {
        setMinimumSize(480, 320);
        setCursor(Qt::CrossCursor);
    }
    void setImage(const QImage& img) {
        m_image = toDisplay(img);
        update();
    }
    void setBoxes(const std::optional<PixelBox>& skin, const std::optional<PixelBox>& ref) {
        m_skin = skin;
        m_ref = ref;
        update();
    }

signals:
    void picked(const PixelBox& box);

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), palette().window());
        if (m_image.isNull()) {
            p.drawText(rect(), Qt::AlignCenter, tr("Open a photo of the client's skin"));
            return;
        }
        const QRect r = target();
        p.drawImage(r, m_image);
        auto outline = [&](const std::optional<PixelBox>& b, const QColor& c) {
            if (!b) return;
            p.setPen(QPen(c, 2));
            p.drawRect(toWidget(*b));
        };
        outline(m_skin, Qt::green);
        outline(m_ref, Qt::white);
    }
    void mousePressEvent(QMouseEvent* e) override { m_press = e->position().toPoint(); }
    void mouseReleaseEvent(QMouseEvent* e) override {
        if (m_image.isNull()) return;
        const QRect r = target();
        const double s = double(m_image.width()) / r.width();
        QRect sel = QRect(m_press, e->position().toPoint()).normalized();
        sel = sel.intersected(r);
        if (sel.isEmpty()) return;
        int x = int((sel.left() - r.left()) * s), y = int((sel.top() - r.top()) * s);
        int w = std::max(1, int(sel.width() * s)), h = std::max(1, int(sel.height() * s));
        if (sel.width() < 4 && sel.height() < 4) { // a click: a 5 x 5 pixel average around it
            x = std::max(0, x - 2);
            y = std::max(0, y - 2);
            w = h = 5;
        }
        w = std::min(w, m_image.width() - x);
        h = std::min(h, m_image.height() - y);
        emit picked({x, y, w, h});
    }

private:
    QRect target() const {
        QSize s = m_image.size().scaled(size(), Qt::KeepAspectRatio);
        return QRect(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
    }
    QRect toWidget(const PixelBox& b) const {
        const QRect r = target();
        const double s = double(r.width()) / m_image.width();
        return QRect(r.left() + int(b.x * s), r.top() + int(b.y * s), std::max(2, int(b.width * s)), std::max(2, int(b.height * s)));
    }
    QImage m_image;
    std::optional<PixelBox> m_skin, m_ref;
    QPoint m_press;
};

SkinFromPhotoDialog::SkinFromPhotoDialog(const Device& device, QWidget* parent) : QDialog(parent), m_device(device) {
    setWindowTitle(tr("Pick the Skin from a Photo"));
    auto* layout = new QVBoxLayout(this);
    auto* openRow = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open Photo…"), this);
    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Photo"), QString(), designFileFilter());
        if (!path.isEmpty() && !openPhoto(path)) m_info->setText(m_error);
    });
    m_pickSkin = new QRadioButton(tr("Pick &bare skin"), this);
    m_pickSkin->setChecked(true);
    m_pickRef = new QRadioButton(tr("Pick a &white or grey reference (optional)"), this);
    auto* clearRef = new QPushButton(tr("No Reference"), this);
    connect(clearRef, &QPushButton::clicked, this, [this] { pickReference(std::nullopt); });
    openRow->addWidget(open);
    openRow->addWidget(m_pickSkin);
    openRow->addWidget(m_pickRef);
    openRow->addWidget(clearRef);
    openRow->addStretch();
    layout->addLayout(openRow);
    m_view = new PhotoPickView(this);
    connect(m_view, &PhotoPickView::picked, this, [this](const PixelBox& b) {
        if (m_pickRef->isChecked())
            pickReference(b);
        else
            pickSkin(b);
    });
    layout->addWidget(m_view, 1);
    auto* resultRow = new QHBoxLayout;
    m_swatch = new QLabel(this);
    m_swatch->setFixedSize(48, 48);
    m_info = new QLabel(tr("Click or drag over bare skin in the photo."), this);
    m_info->setWordWrap(true);
    m_name = new QLineEdit(tr("Client skin"), this);
    m_name->setToolTip(tr("The name of this skin in the studio and in the project"));
    resultRow->addWidget(m_swatch);
    resultRow->addWidget(m_info, 1);
    resultRow->addWidget(new QLabel(tr("Name:"), this));
    resultRow->addWidget(m_name);
    layout->addLayout(resultRow);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_ok = buttons->button(QDialogButtonBox::Ok);
    m_ok->setText(tr("Use This Skin"));
    m_ok->setEnabled(false);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_name, &QLineEdit::textChanged, this, &SkinFromPhotoDialog::recompute);
    layout->addWidget(buttons);
    resize(900, 640);
}

bool SkinFromPhotoDialog::openPhoto(const QString& path) {
    auto img = loadDesign(path);
    if (!img) {
        m_error = errorText(img.error());
        return false;
    }
    setPhoto(*img);
    return true;
}

void SkinFromPhotoDialog::setPhoto(const Image& photo) {
    m_photo = photo;
    m_skinBox.reset();
    m_refBox.reset();
    m_view->setImage(toQImage(m_photo));
    recompute();
}

void SkinFromPhotoDialog::pickSkin(const PixelBox& box) {
    m_skinBox = box;
    m_pickRef->setChecked(false);
    recompute();
}

void SkinFromPhotoDialog::pickReference(const std::optional<PixelBox>& box) {
    m_refBox = box;
    m_pickSkin->setChecked(true); // the next click picks skin again
    recompute();
}

void SkinFromPhotoDialog::setSkinName(const QString& name) { m_name->setText(name); }

void SkinFromPhotoDialog::recompute() {
    m_view->setBoxes(m_skinBox, m_refBox);
    m_result = makeError(ErrorCode::InvalidArgument, "no skin picked yet");
    if (m_skinBox) {
        auto skin = meanColour(m_photo, *m_skinBox);
        std::optional<Rgb> ref;
        Result<Rgb> refColour = Rgb{};
        if (m_refBox) refColour = meanColour(m_photo, *m_refBox);
        if (!skin) {
            m_result = skin.error();
        } else if (!refColour) {
            m_result = refColour.error();
        } else {
            if (m_refBox) ref = *refColour;
            const QString name = m_name->text().trimmed().isEmpty() ? tr("Client skin") : m_name->text().trimmed();
            const std::string id = "photo-" + QUuid::createUuid().toString(QUuid::Id128).left(8).toStdString();
            m_result = substrateFromPhotoColour(*skin, ref, m_device, id, name.toStdString());
        }
    }
    if (m_result) {
        const Rgb c = clampUnit(labToSrgb(m_result->pickedLab));
        QPixmap px(48, 48);
        px.fill(displayColor(c));
        m_swatch->setPixmap(px);
        m_info->setText(tr("Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).")
                            .arg(QLocale().toString(m_result->pickedLab.L, 'f', 1))
                            .arg(QLocale().toString(m_result->pickedLab.a, 'f', 1))
                            .arg(QLocale().toString(m_result->pickedLab.b, 'f', 1))
                            .arg(m_refBox ? tr(", white-balanced on the reference") : QString())
                            .arg(QLocale().toString(m_result->fitDeltaE00, 'f', 2)));
    } else if (m_skinBox) {
        m_swatch->clear();
        m_info->setText(errorText(m_result.error()));
    }
    m_ok->setEnabled(m_result.ok());
}

} // namespace skinscreen::ui

#include "skinfromphotodialog.moc"
