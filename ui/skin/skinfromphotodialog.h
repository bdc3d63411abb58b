#pragma once
// Skin ▸ Pick from Photo…: open a photo of the client's skin, click (or drag a box over) bare
// skin, optionally click a white or grey card in the same photo for white balance, and the
// studio builds a substrate from that colour (core/skin/photoskin.h). The result is a skin of the
// document, saved with the project.

#include <skinscreen/skin/photoskin.h>

#include <QDialog>

#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace skinscreen::ui {

class PhotoPickView;

class SkinFromPhotoDialog : public QDialog {
    Q_OBJECT
public:
    SkinFromPhotoDialog(const Device& device, QWidget* parent = nullptr);

    /// Opens a photo file; false (with the reason in lastError()) when it cannot be read.
    bool openPhoto(const QString& path);
    void setPhoto(const Image& photo);
    /// The bare-skin area and the optional white/grey reference area, in photo pixels.
    void pickSkin(const PixelBox& box);
    void pickReference(const std::optional<PixelBox>& box);
    void setSkinName(const QString& name);
    /// The substrate for the current picks (fails until the skin is picked).
    Result<PhotoSkin> result() const { return m_result; }
    QString lastError() const { return m_error; }

private:
    void recompute();

    Device m_device;
    Image m_photo;
    std::optional<PixelBox> m_skinBox, m_refBox;
    Result<PhotoSkin> m_result = makeError(ErrorCode::InvalidArgument, "no skin picked yet");
    QString m_error;
    PhotoPickView* m_view = nullptr;
    QRadioButton* m_pickSkin = nullptr;
    QRadioButton* m_pickRef = nullptr;
    QLabel* m_swatch = nullptr;
    QLabel* m_info = nullptr;
    QLineEdit* m_name = nullptr;
    QPushButton* m_ok = nullptr;
};

} // namespace skinscreen::ui
