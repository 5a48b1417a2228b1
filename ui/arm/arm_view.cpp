// SPDX-License-Identifier: Apache-2.0
#include "arm/arm_view.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <exception>

#include "render/scene_renderer.h"

namespace calligraphy::ui {

QSurfaceFormat ArmView::requestedFormat() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);  // the renderer's anti-aliasing is the framebuffer's
    return format;
}

bool ArmView::openGlAvailable() {
    QOpenGLContext probe;
    probe.setFormat(requestedFormat());
    return probe.create();
}

ArmView::ArmView(QWidget* parent) : QOpenGLWidget(parent), view_(render::defaultOrbitView()) {
    setFormat(requestedFormat());
    setToolTip(tr("Drag to turn the view, scroll to zoom"));
}

ArmView::~ArmView() {
    releaseRenderer();
}

void ArmView::releaseRenderer() {
    if (!renderer_) {
        return;
    }
    // GL objects are freed in the renderer's destructor: the context must be current.
    makeCurrent();
    renderer_.reset();
    doneCurrent();
}

void ArmView::setScene(const render::SceneState& scene) {
    scene_ = scene;
    update();
}

void ArmView::setView(const render::OrbitView& view) {
    view_ = view;
    update();
}

void ArmView::initializeGL() {
    renderer_.reset();
    QOpenGLContext* context = this->context();
    connect(context, &QOpenGLContext::aboutToBeDestroyed, this, &ArmView::releaseRenderer,
            Qt::UniqueConnection);
    try {
        renderer_ = std::make_unique<render::SceneRenderer>([context](const char* name) {
            return reinterpret_cast<void*>(context->getProcAddress(name));
        });
        glStatus_ = QString::fromStdString(renderer_->contextDescription());
    } catch (const std::exception& error) {
        glStatus_ = tr("The 3D view cannot be drawn here: %1").arg(QString::fromUtf8(error.what()));
    }
}

void ArmView::paintGL() {
    if (!renderer_) {
        QPainter painter(this);
        painter.fillRect(rect(), palette().window());
        painter.setPen(palette().windowText().color());
        painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                         glStatus_);
        return;
    }
    render::SceneState state = scene_;
    state.view = view_;
    // High-DPI: the framebuffer has device pixels.
    state.width = std::max(1, static_cast<int>(std::lround(width() * devicePixelRatioF())));
    state.height = std::max(1, static_cast<int>(std::lround(height() * devicePixelRatioF())));
    try {
        renderer_->draw(state);
    } catch (const std::exception& error) {
        glStatus_ = QString::fromUtf8(error.what());
        renderer_.reset();
    }
}

void ArmView::mousePressEvent(QMouseEvent* event) {
    lastMouse_ = event->pos();
}

void ArmView::mouseMoveEvent(QMouseEvent* event) {
    if (!(event->buttons() & Qt::LeftButton)) {
        return;
    }
    const QPoint delta = event->pos() - lastMouse_;
    lastMouse_ = event->pos();
    view_.azimuth -= delta.x() * 0.4;
    view_.elevation = std::clamp(view_.elevation + delta.y() * 0.3, -5.0, 85.0);
    update();
}

void ArmView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    view_.distance = std::clamp(view_.distance * std::pow(0.9, steps), 150.0, 2500.0);
    update();
}

}  // namespace calligraphy::ui
