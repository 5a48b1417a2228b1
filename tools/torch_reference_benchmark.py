#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The evaluator's network (engine/evaluation/autoencoder.h, Table 1 as we read it) in PyTorch,
timed the way calligraphy-benchmarks times ours, so the two can be compared side by side:

    /usr/bin/python3 tools/torch_reference_benchmark.py        # Debian's python3-torch
    /usr/bin/python3 tools/torch_reference_benchmark.py --batches 1 --no-training
    build/release/bin/calligraphy-benchmarks --benchmark_filter='ScoreBatch|TrainEpoch'

Needs Debian's python3-torch and libopenblas0-pthread (without OpenBLAS, Debian's torch falls
back to the reference BLAS and is several times slower). Not a test: timings are for people.
"""
import argparse
import statistics
import time

import torch
from torch import nn



def autoencoder():
    return nn.Sequential(
        nn.Conv2d(1, 32, 4, 2, 1), nn.ReLU(),
        nn.Conv2d(32, 64, 4, 2, 1), nn.ReLU(),
        nn.Conv2d(64, 128, 4, 2, 2), nn.ReLU(),
        nn.Flatten(),
        nn.Linear(2048, 1024), nn.ReLU(),
        nn.Linear(1024, 512), nn.ReLU(),
        nn.Linear(512, 1024), nn.ReLU(),
        nn.Linear(1024, 2048), nn.ReLU(),
        nn.Unflatten(1, (128, 4, 4)),
        nn.ConvTranspose2d(128, 64, 3, 2, 1), nn.ReLU(),
        nn.ConvTranspose2d(64, 32, 4, 2, 1), nn.ReLU(),
        nn.ConvTranspose2d(32, 1, 4, 2, 1), nn.Sigmoid(),
    )


def score(net, images):
    with torch.no_grad():
        reconstruction = net(images)
        x = images.flatten(1)
        y = reconstruction.flatten(1)
        return (x * y).sum(1) / (x.norm(dim=1) * y.norm(dim=1) + 1e-6)


def median_seconds(function, repeats):
    function()  # warm-up: allocations, thread start
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--batches", type=int, nargs="+", default=[1, 60, 480],
                        help="batch sizes to score (default: 1 60 480)")
    parser.add_argument("--no-training", action="store_true", help="skip the training epoch")
    parser.add_argument("--threads", type=int, default=2, help="PyTorch's threads (default 2)")
    arguments = parser.parse_args()
    torch.set_num_threads(arguments.threads)
    torch.manual_seed(1)
    net = autoencoder()
    parameters = sum(p.numel() for p in net.parameters())
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, {parameters:,} parameters")
    for batch in arguments.batches:
        images = torch.rand(batch, 1, 28, 28)
        seconds = median_seconds(lambda: score(net, images), 200 if batch == 1 else 20)
        print(f"score batch {batch:4d}: {batch / seconds:9.1f} images/s (median of runs)")
    if arguments.no_training:
        return
    images = torch.rand(4500, 1, 28, 28)
    optimiser = torch.optim.Adam(net.parameters(), lr=1e-3)

    def epoch():
        for start in range(0, 4500, 64):
            batch = images[start:start + 64]
            optimiser.zero_grad()
            loss = ((net(batch) - batch) ** 2).sum() / (2 * batch.shape[0])
            loss.backward()
            optimiser.step()

    print(f"train epoch of 4500 images, batch 64: {median_seconds(epoch, 3):.2f} s")


if __name__ == "__main__":
    main()
