# analysis/ reads only CSV files; it does not link the engine.
