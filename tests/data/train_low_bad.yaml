sac: {batch_size: 16}
schedule: {epochs: 2, updates_per_epoch: -5}
