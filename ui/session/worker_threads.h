// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QObject>
#include <functional>
#include <utility>
#include <vector>

class QThread;

namespace calligraphy::ui {

/// The threads the session's long work runs on. Each job gets its own QThread, so a short job
/// (scoring a dropped image) never waits behind a long one (a learning run). The engine's own
/// thread pool serialises their parallel loops, so two jobs share the cores rather than
/// oversubscribing them.
///
/// Jobs never touch widgets: they hand results back with post(), which queues a call on the
/// GUI thread. The owner must call waitForAll() before anything a job references dies.
class WorkerThreads : public QObject {
    Q_OBJECT

  public:
    explicit WorkerThreads(QObject* parent = nullptr);
    ~WorkerThreads() override;

    /// Runs `job` on a new thread; the thread is deleted when the job returns.
    void start(std::function<void()> job);
    /// Blocks until every job started so far has returned.
    void waitForAll();
    int running() const { return static_cast<int>(threads_.size()); }

  private:
    // Ids, not pointers, identify a finished job: a deleted thread's address can be reused.
    std::vector<std::pair<quint64, QThread*>> threads_;
    quint64 nextId_ = 0;
};

/// Queues `call` to run on `receiver`'s thread (the GUI thread for the session); dropped if
/// the receiver is gone by then.
void post(QObject* receiver, std::function<void()> call);

}  // namespace calligraphy::ui
