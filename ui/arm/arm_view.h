// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QOpenGLWidget>
#include <QPoint>
#include <QString>
#include <QSurfaceFormat>
#include <memory>

#include "render/scene_state.h"

namespace calligraphy::render {
class SceneRenderer;
}

namespace calligraphy::ui {

/// The engine's 3D scene (render/scene_renderer.h) in a QOpenGLWidget: the renderer loads its GL
/// table through the widget's context (getProcAddress; a 3.3 core profile, 4× multisampling),
/// draws the SceneState it is given into the widget's framebuffer, and is freed with the
/// context (re-docking the panel makes a new one). Drag to orbit, wheel to zoom. When the
/// context cannot run the renderer, the reason is shown in place of the scene.
class ArmView : public QOpenGLWidget {
    Q_OBJECT

  public:
    explicit ArmView(QWidget* parent = nullptr);
    ~ArmView() override;

    /// The context the view asks for: OpenGL 3.3 core, 24-bit depth, 4× multisampling.
    static QSurfaceFormat requestedFormat();
    /// Whether this platform can make such a context at all (the offscreen platform of the
    /// tests cannot): without one the panel shows why instead of a blank view.
    static bool openGlAvailable();

    /// The scene to draw (its view is replaced by the one the mouse controls).
    void setScene(const render::SceneState& scene);
    const render::OrbitView& view() const { return view_; }
    void setView(const render::OrbitView& view);
    /// Empty until initializeGL ran; then the context's description or the reason it failed.
    const QString& glStatus() const { return glStatus_; }
    bool rendererReady() const { return renderer_ != nullptr; }

    QSize sizeHint() const override { return {640, 400}; }
    QSize minimumSizeHint() const override { return {320, 200}; }

  protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    void releaseRenderer();

    std::unique_ptr<render::SceneRenderer> renderer_;
    render::SceneState scene_;
    render::OrbitView view_;
    QPoint lastMouse_;
    QString glStatus_;
};

}  // namespace calligraphy::ui
