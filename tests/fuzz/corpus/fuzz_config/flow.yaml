{ground: {method: gpf}, odometry: null}
