// SPDX-License-Identifier: Apache-2.0
#include "session/worker_threads.h"

#include <QMetaObject>
#include <QThread>
#include <algorithm>

namespace calligraphy::ui {

WorkerThreads::WorkerThreads(QObject* parent) : QObject(parent) {}

WorkerThreads::~WorkerThreads() {
    waitForAll();
}

void WorkerThreads::start(std::function<void()> job) {
    QThread* thread = QThread::create(std::move(job));
    const quint64 id = nextId_++;
    threads_.emplace_back(id, thread);
    // finished is emitted on the worker thread; the queued slot runs here, on the owner's.
    connect(
        thread, &QThread::finished, this,
        [this, id] {
            const auto found = std::find_if(threads_.begin(), threads_.end(),
                                            [id](const auto& entry) { return entry.first == id; });
            if (found != threads_.end()) {
                QThread* done = found->second;
                threads_.erase(found);
                done->wait();
                delete done;
            }
        },
        Qt::QueuedConnection);
    thread->start();
}

void WorkerThreads::waitForAll() {
    for (const auto& entry : threads_) {
        entry.second->wait();
        delete entry.second;
    }
    threads_.clear();
}

void post(QObject* receiver, std::function<void()> call) {
    QMetaObject::invokeMethod(receiver, std::move(call), Qt::QueuedConnection);
}

}  // namespace calligraphy::ui
