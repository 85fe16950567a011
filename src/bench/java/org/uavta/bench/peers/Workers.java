package org.uavta.bench.peers;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/** The threads of one exact solve ({@link RouteExact}): a fixed number of daemon threads, ended with the solve. */
final class Workers implements AutoCloseable {

    final int threads;
    private final ExecutorService pool;

    Workers(int threads) {
        this.threads = Math.max(1, threads);
        this.pool = Executors.newFixedThreadPool(this.threads, task -> {
            Thread t = new Thread(task, "route-exact");
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Runs {@code tasks} and waits for every one; their results in order.
     *
     * @throws IllegalStateException if one failed (its cause) or the wait was interrupted
     */
    <T> List<T> all(List<Callable<T>> tasks) {
        List<T> out = new ArrayList<>();
        try {
            for (Future<T> f : pool.invokeAll(tasks)) {
                out.add(f.get());
            }
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException e) {
            throw new IllegalStateException(e.getCause().getMessage(), e.getCause());
        }
    }

    @Override
    public void close() {
        pool.shutdownNow();
    }
}
