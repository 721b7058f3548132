using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// The devices of a remote player, as an <see cref="IDeviceSource"/> for an <see cref="EgoMDMBody"/>: hand it
    /// the player's messages as your netcode receives them (<see cref="Receive"/>, unreliable and unordered is
    /// enough) and the body plays them back through the core's <see cref="RemotePlayerReceiver"/> (jitter buffer,
    /// interpolation, brief extrapolation, untracked across long gaps). Arrivals and reads are timed on
    /// <c>Time.realtimeSinceStartupAsDouble</c>, the clock <see cref="EgoMDMBody"/> ticks on. The readings are in the
    /// sender's tracking space: give the body a tracking space where the remote player should stand.
    /// Allocation-free per message and per frame.
    /// </summary>
    [AddComponentMenu("EgoMDM/Remote Player Source")]
    [HelpURL(DocumentationUrl)]
    public sealed class RemotePlayerSource : MonoBehaviour, IDeviceSource
    {
        /// <summary>The page that documents the stream (Documentation~/network-format.md).</summary>
        public const string DocumentationUrl = "https://github.com/egomdm/com.egomdm.body/blob/main/Documentation~/network-format.md";

        [SerializeField]
        [Tooltip("Follow the network's jitter (on), or play a fixed delay behind the fastest messages (off).")]
        bool m_AdaptiveDelay = true;

        [SerializeField]
        [Tooltip("Seconds behind the fastest messages: the fixed delay, or the adaptive one's start.")]
        [Range(0f, 1f)]
        float m_PlaybackDelay = 0.1f;

        [SerializeField]
        [Tooltip("Seconds the devices are carried on past the newest frame before they read untracked.")]
        [Range(0f, 0.5f)]
        float m_MaxExtrapolation = 0.1f;

        RemotePlayerReceiver m_Receiver;

        public bool adaptiveDelay { get => m_AdaptiveDelay; set { m_AdaptiveDelay = value; m_Receiver = null; } }
        public float playbackDelay { get => m_PlaybackDelay; set { m_PlaybackDelay = value; m_Receiver = null; } }
        public float maxExtrapolation { get => m_MaxExtrapolation; set { m_MaxExtrapolation = value; m_Receiver = null; } }

        /// <summary>The core receiver (made on first use; changing a setting above starts a new one).</summary>
        public RemotePlayerReceiver receiver
        {
            get
            {
                if (m_Receiver == null)
                {
                    RemotePlayerReceiverSettings s = RemotePlayerReceiverSettings.Default;
                    s.adaptiveDelay = m_AdaptiveDelay;
                    s.playbackDelay = m_PlaybackDelay;
                    s.maxExtrapolation = m_MaxExtrapolation;
                    m_Receiver = new RemotePlayerReceiver(s);
                }
                return m_Receiver;
            }
        }

        /// <summary>What happened to the messages so far (refusals by reason, late frames, gaps).</summary>
        public RemotePlayerCounters counters => receiver.Counters;

        /// <summary>Whether the player's body has arrived, and the body (the default one until then).</summary>
        public bool hasBody => receiver.HasBody;
        public BodyShape body => receiver.Body;

        /// <summary>Takes one message of the player's stream, as it arrived now; false when it was refused (counted).</summary>
        public bool Receive(ReadOnlySpan<byte> message) => receiver.Receive(message, Time.realtimeSinceStartupAsDouble);

        /// <summary>The player's three devices now (<see cref="IDeviceSource"/>).</summary>
        public void Read(Span<DeviceReading> readings) => receiver.Read(Time.realtimeSinceStartupAsDouble, readings);

        /// <summary>Forgets the stream (a new connection, another player).</summary>
        public void ResetStream() => receiver.Reset();
    }
}
